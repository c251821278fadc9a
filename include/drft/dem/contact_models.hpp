// The contact sub-model registry: one table per family (normal, damping, tangential, rolling),
// one row per model, as LAMMPS' gran_sub_mod_register.cpp. A row names the model, gives its enum
// value (what the kernel in contact_law.hpp switches on), the `contact` keys only it uses, how
// those keys are read and validated, and the constant the kernel needs. An unknown name is always
// a ConfigError naming the JSON path and the accepted names; adding a model is one row (plus its
// case in the kernel).
#pragma once

#include <string>
#include <vector>

#include "drft/dem/contact_law.hpp"

namespace drft::dem {

template <class Id>
struct SubModel {
  const char* name;
  Id id;
  std::vector<const char*> keys;                   // keys of `contact` only this model (or its kin) uses
  void (*read)(ConfigReader& contact, ContactParams& p);  // reads and validates them (nullptr: none)
  // The kernel constant (normal_coef, damp_coef or tangential_coef) from the parameters and the
  // partly built law (nullptr: 0).
  double (*coefficient)(const ContactParams& p, const ContactLaw& law);
};

const std::vector<SubModel<NormalModel>>& normal_models();
const std::vector<SubModel<DampingModel>>& damping_models();
const std::vector<SubModel<TangentialModel>>& tangential_models();
const std::vector<SubModel<RollingModel>>& rolling_models();

// "a, b, c": the names of a family, in table order.
template <class Id>
std::string model_names(const std::vector<SubModel<Id>>& table) {
  std::string s;
  for (const auto& m : table) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

// The row named `name`; ConfigError at `path` naming the accepted names otherwise.
template <class Id>
const SubModel<Id>& find_model(const std::vector<SubModel<Id>>& table, const std::string& name,
                               const std::string& path);

// The row of an enum value (every value has one; a missing row is a programming error: std::logic_error).
template <class Id>
const SubModel<Id>& model_of(const std::vector<SubModel<Id>>& table, Id id);

// Reads `key` (default `fallback`) of the `contact` reader as a model of `table`, then the row's own
// keys; keys that belong to other rows of the family are refused naming the models that use them.
template <class Id>
const SubModel<Id>& read_model(ConfigReader& contact, const std::string& key, const std::string& fallback,
                               const std::vector<SubModel<Id>>& table, ContactParams& p);

}  // namespace drft::dem
