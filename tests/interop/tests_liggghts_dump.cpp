// The LIGGGHTS text-dump reader and the frame import on small hand-written dumps: what is read,
// and every refusal names the file, the line (and the column) and a remedy.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "interop/LiggghtsDump.hpp"
#include "interop/LiggghtsFrame.hpp"
#include "interop/LiggghtsImport.hpp"
#include "tests/Messages.hpp"

namespace bedshear {
namespace {

using test::has;
using test::message_of;

const std::string kHead =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n"
    "0 0.02\n";

std::string two_atoms(const std::string& columns = "id type x y z vx vy vz radius") {
  return kHead + "ITEM: ATOMS " + columns + "\n" + "2 1 0.005 0.005 0.001 0 0 0 0.001\n" +
         "1 2 0.002 0.003 0.004 0.1 0 0 0.0015\n";
}

std::string local(const std::string& rows, long long n, long long step = 100) {
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ENTRIES\n" +
         std::to_string(n) + "\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.02\n" +
         "ITEM: ENTRIES c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6]\n" + rows;
}

ImportSettings settings() {
  ImportSettings s;
  s.dt = 1e-6;
  s.species = {"small", "large"};
  return s;
}

TEST(LiggghtsDump, ReadsFramesBoxAndColumns) {
  const auto frames = parse_dump(two_atoms() + two_atoms(), "a.dump");
  ASSERT_EQ(frames.size(), 2u);
  const DumpFrame& f = frames[1];
  EXPECT_EQ(f.step, 100);
  EXPECT_EQ(f.line, 12);
  EXPECT_TRUE(f.periodic[0] && f.periodic[1] && !f.periodic[2]);
  EXPECT_EQ(f.box_hi.z, 0.02);
  ASSERT_EQ(f.rows(), 2u);
  EXPECT_EQ(f.column("radius"), 8);
  EXPECT_EQ(f.at(1, 2), 0.002);
}

TEST(LiggghtsDump, TruncatedFrameNamesTheLine) {
  std::string text = two_atoms();
  text.resize(text.rfind("1 2 0.002"));
  const std::string m = message_of([&] { parse_dump(text, "cut.dump"); });
  EXPECT_TRUE(has(m, "cut.dump") && has(m, "truncated") && has(m, "remedy")) << m;
  const std::string next = message_of([&] { parse_dump(text + two_atoms(), "cut.dump"); });
  EXPECT_TRUE(has(next, "cut.dump:11") && has(next, "ends after 1 of its 2 rows")) << next;
  // Cut inside the last row.
  const std::string whole = two_atoms();
  const std::string mid =
      message_of([&] { parse_dump(whole.substr(0, whole.size() - 12), "mid.dump"); });
  EXPECT_TRUE(has(mid, "mid.dump:11") && has(mid, "ends inside row 2 of 2") &&
              has(mid, "truncated"))
      << mid;
}

TEST(LiggghtsDump, NanNamesLineAndColumn) {
  std::string text = two_atoms();
  text.replace(text.find("0.1 0 0"), 3, "nan");
  const std::string m = message_of([&] { parse_dump(text, "n.dump"); });
  EXPECT_TRUE(has(m, "n.dump:11") && has(m, "column 'vx'") && has(m, "not a finite number")) << m;
}

TEST(LiggghtsDump, RowOfTheWrongLengthAndForeignHeadersAreRefused) {
  std::string text = two_atoms();
  text.replace(text.find(" 0.001\n"), 6, "");  // the first row, not the file's last
  const std::string m = message_of([&] { parse_dump(text, "w.dump"); });
  EXPECT_TRUE(has(m, "w.dump:10") && has(m, "a row of 8 values")) << m;
  EXPECT_TRUE(has(message_of([&] { parse_dump("hello\n", "h.dump"); }), "ITEM: TIMESTEP"));
  EXPECT_TRUE(has(message_of([&] { parse_dump("", "e.dump"); }), "no frame"));
}

TEST(LiggghtsDump, CountBeyondTheRowsTheFileHoldsIsTruncationNotAllocation) {
  // The count is the file's word: 2^63 - 1 rows are not reserved, the frame ends truncated.
  std::string text = two_atoms();
  text.replace(text.find("ATOMS\n2\n"), 8, "ATOMS\n9223372036854775807\n");
  const std::string m = message_of([&] { parse_dump(text, "big.dump"); });
  EXPECT_TRUE(has(m, "big.dump") && has(m, "truncated")) << m;
}

TEST(LiggghtsFrame, AtomIdsBeyondExactIntegersAreRefused) {
  // An id is converted to bedshear's integer id only when a double holds it exactly.
  for (const std::string id : {"1e300", "9007199254740994", "0.5"}) {
    std::string text = two_atoms();
    text.replace(text.find("\n2 1 0.005"), 2, "\n" + id);
    const auto f = parse_dump(text, "id.dump");
    const std::string m = message_of([&] { import_frame(f[0], nullptr, settings()); });
    EXPECT_TRUE(has(m, "id.dump:10") && has(m, "not an atom id (whole, from 1 to 2^53)")) << m;
  }
  // A contact naming such an atom is one the atoms frame does not hold.
  ImportSettings s = settings();
  s.contact_keywords = {"id", "force"};
  const auto a = parse_dump(two_atoms(), "a.dump");
  const auto c = parse_dump(local("1e20 1 0 0 0 -0.5\n", 1), "c.dump");
  const std::string m = message_of([&] { import_frame(a[0], &c[0], s); });
  EXPECT_TRUE(has(m, "c.dump:10") && has(m, "names atom 1e+20")) << m;
}

TEST(LiggghtsFrame, AtomsByIdWithSpeciesOfTheirType) {
  const auto f = parse_dump(two_atoms(), "a.dump");
  const ImportedFrame fr = import_frame(f[0], nullptr, settings());
  const GrainsSnapshot& g = fr.snapshot.grains;
  EXPECT_EQ(fr.snapshot.time, 100 * 1e-6);
  ASSERT_EQ(g.id, (std::vector<std::int64_t>{0, 1}));  // LIGGGHTS's ids less one, in order
  EXPECT_EQ(g.species, (std::vector<int>{1, 0}));
  EXPECT_EQ(g.radius[0], 0.0015);
  EXPECT_EQ(g.velocity[0].x, 0.1);
  // Missing optional columns are said, and written as zero (omega) or not at all (force).
  EXPECT_EQ(fr.notes.size(), 2u);
  EXPECT_TRUE(fr.force.empty());
}

TEST(LiggghtsFrame, MissingColumnsAreNamed) {
  auto msg = [](const std::string& columns) {
    return message_of(
        [&] { import_frame(parse_dump(two_atoms(columns), "m.dump")[0], nullptr, settings()); });
  };
  const std::string no_radius = msg("id type x y z vx vy vz mass");
  EXPECT_TRUE(has(no_radius, "m.dump:1") && has(no_radius, "'radius'")) << no_radius;
  const std::string part = msg("id type x y z vx vy q radius");
  EXPECT_TRUE(has(part, "lacks column vz") && has(part, "remedy")) << part;
  EXPECT_TRUE(has(msg("id q x y z vx vy vz radius"), "no column 'type'"));
}

TEST(LiggghtsFrame, TypeWithoutSpeciesAndTwiceTheSameIdAreRefused) {
  ImportSettings one = settings();
  one.species = {"small"};
  const auto f = parse_dump(two_atoms(), "t.dump");
  const std::string m = message_of([&] { import_frame(f[0], nullptr, one); });
  EXPECT_TRUE(has(m, "t.dump:11") && has(m, "type' holds 2") && has(m, "--species")) << m;
  std::string twice = two_atoms();
  twice.replace(twice.find("\n1 2 "), 4, "\n2 2");
  EXPECT_TRUE(has(message_of([&] { import_frame(parse_dump(twice, "d")[0], nullptr, settings()); }),
                  "appears twice"));
}

TEST(LiggghtsFrame, ContactsOnTheLargerIdAtTheMiddleOfTheOverlap) {
  // LIGGGHTS's atom 2 (r 1 mm, z 1.6 mm) under atom 1 (r 1.5 mm, z 4 mm): 0.1 mm overlap.
  std::string atoms = two_atoms();
  atoms.replace(atoms.find("2 1 0.005 0.005 0.001"), 21, "2 1 0.002 0.003 0.0016");
  ImportSettings s = settings();
  s.contact_keywords = {"id", "force"};
  // LIGGGHTS's force is on its first atom: 2 pushed down by 1 (-z).
  const auto c = parse_dump(local("2 1 0 0 0 -0.5\n", 1), "c.dump");
  const auto a = parse_dump(atoms, "a.dump");
  const ImportedFrame fr = import_frame(a[0], &c[0], s);
  const ContactsSnapshot& k = fr.snapshot.contacts;
  ASSERT_EQ(k.i.size(), 1u);
  EXPECT_EQ(k.i[0], 1);  // bedshear ids: 2 -> 1, 1 -> 0; i the larger
  EXPECT_EQ(k.j[0], 0);
  EXPECT_DOUBLE_EQ(k.force_normal[0].z, -0.5);  // on i, LIGGGHTS's first atom here
  EXPECT_NEAR(norm(k.force_tangential[0]), 0, 1e-15);
  // Centres 2.4 mm apart, radii 1.5 + 1 mm: overlap 0.1 mm, middle 1.45 mm below the upper one.
  EXPECT_NEAR(k.point[0].z, 0.004 - 0.00145, 1e-15);
  EXPECT_DOUBLE_EQ(fr.force_contact_grains[1].z, -0.5);
  EXPECT_DOUBLE_EQ(fr.force_contact_grains[0].z, 0.5);
  // The same contact written the other way round (force on atom 1, up) is the same contact.
  const auto swapped = parse_dump(local("1 2 0 0 0 0.5\n", 1), "c.dump");
  const ImportedFrame fs = import_frame(a[0], &swapped[0], s);
  EXPECT_EQ(fs.snapshot.contacts.i[0], 1);
  EXPECT_DOUBLE_EQ(fs.snapshot.contacts.force_normal[0].z, -0.5);
  // A dump of other width than its keywords, and a contact of an unknown atom, are refused.
  s.contact_keywords = {"id", "force", "delta"};
  EXPECT_TRUE(
      has(message_of([&] { import_frame(a[0], &c[0], s); }), "the keywords id force delta make 7"));
  s.contact_keywords = {"id", "force"};
  const auto stray = parse_dump(local("7 1 0 0 0 -0.5\n", 1), "c.dump");
  const std::string m = message_of([&] { import_frame(a[0], &stray[0], s); });
  EXPECT_TRUE(has(m, "c.dump:10") && has(m, "atom 7")) << m;
  s.contact_keywords = {"id", "history"};
  EXPECT_TRUE(has(message_of([&] { import_frame(a[0], &c[0], s); }), "'history' is not a keyword"));
}

TEST(LiggghtsImport, MismatchedTimestepsAndRepeatedFramesAreRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "bedshear_import_mismatch";
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a.dump").string(), c = (dir / "c.dump").string();
  std::ofstream(a) << two_atoms();
  std::ofstream(c) << local("2 1 0 0 0 -0.5\n", 1, 200);
  ImportRequest r;
  r.atom_files = {a};
  r.contact_files = {c};
  r.settings = settings();
  r.settings.contact_keywords = {"id", "force"};
  r.folder = (dir / "run").string();
  const std::string m = message_of([&] { import_liggghts(r); });
  EXPECT_TRUE(has(m, c + ":1") && has(m, "timestep 200 have no atoms frame")) << m;
  r.contact_files.clear();
  r.atom_files = {a, a};
  EXPECT_TRUE(
      has(message_of([&] { import_liggghts(r); }), "timestep 100 of the atoms dumps is also"));
  r.atom_files = {a};
  r.settings.dt = 0;
  EXPECT_TRUE(has(message_of([&] { import_liggghts(r); }), "--dt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));  // nothing written before all is checked
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace bedshear
