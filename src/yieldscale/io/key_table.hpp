// One table of typed configuration keys (LAMMPS registry habit; the jax-md **kwargs lesson):
// every key has a type, a default (the Params member's), an allowed range and a doc line.
// An unknown key is an error that names the closest valid key.
#pragma once
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/io/params.hpp"

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace ys::io {

// Bad input. The CLI prints the message on one line and exits with code 2.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Value = std::variant<long long, double, std::string>;

struct KeySpec {
  std::string name;
  std::string type;     // "integer" | "real" | "string"
  std::string allowed;  // human-readable allowed values, e.g. "2 <= L <= 4096"
  std::string doc;
  bool physics = true;  // changing it changes the physics (campaigns refuse to mix)
  std::function<bool(Params&, const Value&)> set;  // false: value not allowed
  std::function<Value(const Params&)> get;
  // The value a database made before this key existed ran with, when that is not today's
  // default (a key whose default changed the physics, e.g. the boundary spacings).
  std::optional<Value> legacy;
  // Why the range is narrower than the type allows (physical or numerical limit); shown by
  // `yieldscale keys` and in the message refusing a value. Empty: the range says it all.
  std::string why;
};

const std::vector<KeySpec>& param_keys();
std::vector<std::string> param_key_names();
const KeySpec* find_param_key(const std::string& name);

// Set one key; `where` names the source for messages ("config.toml", "command line").
void set_param(Params& p, const std::string& key, const Value& v, const std::string& where);
// Parse text according to the key's type, then set.
void set_param_text(Params& p, const std::string& key, const std::string& text,
                    const std::string& where);
// Applies every key of a flat TOML table. Keys listed in `skip` are left to the caller.
void apply_toml(Params& p, const toml::table& t, const std::string& where,
                const std::vector<std::string>& skip = {});
// Reads a TOML file of flat keys (missing/unreadable file or syntax error -> ConfigError).
Params load_params_file(const std::string& path, Params base = {});
// Cross-key checks (e.g. the box must be wider than the neighbour cutoff).
void validate(const Params& p, const std::string& where);
// The effective parameters (derived values resolved), for results and stores.
nlohmann::json params_to_json(const Params& p);
std::string describe_keys();  // the configuration reference, one line per key

}  // namespace ys::io
