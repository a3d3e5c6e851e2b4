#pragma once
// A drag law gives the coefficient K of one grain, F_d = K (u_f - v_p), N s/m, from the grain
// diameter d, the void fraction alpha and the slip speed |u_f - v_p| at the grain, and the
// liquid's density and dynamic viscosity. Each law is a small class named after its source.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bedshear {

struct DragInput {
  double d = 0;      // grain diameter, m
  double alpha = 1;  // void fraction at the grain
  double slip = 0;   // |u_f - v_p|, m/s
  double rho = 0;    // liquid density, kg/m^3
  double mu = 0;     // liquid dynamic viscosity, Pa s
};

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  virtual std::string_view name() const = 0;
  virtual double coefficient(const DragInput& in) const = 0;  // K, N s/m
};

// Scene names of the laws, default first.
const std::vector<std::string>& drag_law_names();
// Throws InputError naming `where` for an unknown name.
std::unique_ptr<DragLaw> make_drag_law(const std::string& name,
                                       const std::string& where = "drag.law");

}  // namespace bedshear
