#include "common/Params.hpp"

#include "common/Error.hpp"

namespace bedshear {

template <class T>
const T& Params::get(const std::string& key) const {
  auto it = values_.find(key);
  // Reaching either throw is a programming error: the reader fills every schema key.
  if (it == values_.end()) throw Error("parameter '" + section_ + "." + key + "' was not set");
  if (const T* v = std::get_if<T>(&it->second)) return *v;
  throw Error("parameter '" + section_ + "." + key + "' has another type");
}

double Params::real(const std::string& key) const {
  auto it = values_.find(key);
  if (it != values_.end())
    if (const long long* i = std::get_if<long long>(&it->second)) return static_cast<double>(*i);
  return get<double>(key);
}
long long Params::integer(const std::string& key) const {
  return get<long long>(key);
}
bool Params::boolean(const std::string& key) const {
  return get<bool>(key);
}
const std::string& Params::text(const std::string& key) const {
  return get<std::string>(key);
}
Vec3 Params::vector3(const std::string& key) const {
  return get<Vec3>(key);
}
const std::vector<double>& Params::real_list(const std::string& key) const {
  return get<std::vector<double>>(key);
}
const Table& Params::table(const std::string& key) const {
  return get<Table>(key);
}
const Value& Params::value(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw Error("parameter '" + section_ + "." + key + "' was not set");
  return it->second;
}

Params Params::defaults(const SectionSchema& schema) {
  Params p(schema.name);
  for (const auto& spec : schema.params) {
    if (!spec.default_value)
      throw InputError(schema.name + "." + spec.key, "required key is missing",
                       "set '" + spec.key + "' in [" + schema.name + "]");
    p.set(spec.key, *spec.default_value);
  }
  return p;
}

}  // namespace bedshear
