#include "yieldscale/campaign/campaign_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"

namespace ys::campaign {
namespace {

using io::ConfigError;
namespace fs = std::filesystem;

const std::vector<std::string> kGridKeys{"L",    "sigma", "trials",
                                         "name", "db",    "checkpoint_every_s"};
const std::vector<std::string> kDerived{"L", "sigma", "trial", "N"};

// Valid top-level keys: the key table minus what the grid sets, plus the grid keys.
std::vector<std::string> valid_keys() {
  std::vector<std::string> v;
  for (const auto& n : io::param_key_names())
    if (n != "L" && n != "sigma" && n != "trial") v.push_back(n);
  v.insert(v.end(), kGridKeys.begin(), kGridKeys.end());
  return v;
}

const toml::array& list(const toml::table& t, const std::string& key, const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) throw ConfigError(fmt::format("{}: missing key '{}' (a list)", where, key));
  const toml::array* a = n->as_array();
  if (!a)
    throw ConfigError(fmt::format("{}: key '{}' must be a list, e.g. {} = [...]", where, key, key));
  if (a->empty()) throw ConfigError(fmt::format("{}: key '{}' is an empty list", where, key));
  return *a;
}

template <class T>
void no_duplicates(std::vector<T> v, const std::string& key, const std::string& where) {
  std::sort(v.begin(), v.end());
  const auto it = std::adjacent_find(v.begin(), v.end());
  if (it != v.end())
    throw ConfigError(fmt::format("{}: key '{}' lists the value {} twice", where, key, *it));
}

std::string show(const nlohmann::json& v) { return v.is_null() ? "(absent)" : v.dump(); }

}  // namespace

Params CampaignSpec::trial_params(int L, double sigma, int trial) const {
  Params p = base;
  p.L = L;
  p.sigma = sigma;
  p.trial = trial;
  return p;
}

nlohmann::json CampaignSpec::config() const {
  nlohmann::json j = io::params_to_json(base);
  for (const auto& k : kDerived) j.erase(k);
  return j;
}

nlohmann::json CampaignSpec::grid() const {
  return {{"L", sizes}, {"sigma", sigmas}, {"trials", trials}};
}

CampaignSpec load_campaign(const std::string& path) {
  if (fs::is_directory(path))
    throw ConfigError(fmt::format("{}: is a directory, not a campaign file (or database)", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("{}: cannot read the campaign file", path));
  // A database (or any binary file) given where a campaign file is expected: named as such, not
  // as a TOML syntax error.
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  in.clear();
  in.seekg(0);
  if (head.rfind(std::string("SQLite format 3\0", 16), 0) == 0)
    throw ConfigError(fmt::format(
        "{}: is an SQLite database, not a campaign file (TOML); `campaign run` and `campaign "
        "estimate` take the campaign file, `campaign status`/`export`/`dump` also take the "
        "database",
        path));
  const std::string ext = fs::path(path).extension().string();
  const bool binary = head.find('\0') != std::string::npos;
  if (ext == ".db" || ext == ".sqlite" || ext == ".sqlite3")  // an empty or foreign "database"
    throw ConfigError(fmt::format(
        "{}: not a yieldscale campaign database (no SQLite header{}); a campaign file is TOML, "
        "e.g. campaign.toml",
        path, head.empty() ? ": the file is empty" : ""));
  toml::table t;
  try {
    t = toml::parse(in, path);
  } catch (const toml::parse_error& e) {
    if (binary)
      throw ConfigError(fmt::format(
          "{}: not a yieldscale campaign database (no SQLite header), nor a campaign file (TOML "
          "syntax error at line {}: {})",
          path, e.source().begin.line, e.description()));
    throw ConfigError(
        fmt::format("{}:{}: TOML syntax error: {}", path, e.source().begin.line, e.description()));
  }
  const auto valid = valid_keys();
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (std::find(valid.begin(), valid.end(), key) == valid.end())
      throw ConfigError(fmt::format("{}: unknown key '{}' (did you mean '{}'?)", path, key,
                                    io::closest(key, valid)));
  }
  CampaignSpec s;
  s.source = path;
  io::apply_toml(s.base, t, path, kGridKeys);  // physics keys, dim and seed, with their ranges

  for (const auto& node : list(t, "L", path)) {
    const auto v = node.value_exact<long long>();
    if (!v) throw ConfigError(fmt::format("{}: key 'L' must be a list of integers", path));
    Params p = s.base;
    io::set_param(p, "L", *v, path);
    io::validate(p, path);
    s.sizes.push_back(p.L);
  }
  for (const auto& node : list(t, "sigma", path)) {
    const auto v = node.value<double>();  // integers are accepted as reals
    if (!v) throw ConfigError(fmt::format("{}: key 'sigma' must be a list of reals", path));
    Params p = s.base;
    io::set_param(p, "sigma", *v, path);
    s.sigmas.push_back(p.sigma);
  }
  no_duplicates(s.sizes, "L", path);
  no_duplicates(s.sigmas, "sigma", path);

  const toml::node* tr = t.get("trials");
  if (!tr) throw ConfigError(fmt::format("{}: missing key 'trials' (trials per point)", path));
  const auto n = tr->value_exact<long long>();
  if (!n || *n < 1 || *n > 1000000000)
    throw ConfigError(
        fmt::format("{}: key 'trials' = {} is not allowed (allowed: integer, "
                    "1 <= trials <= 1000000000)",
                    path, n ? std::to_string(*n) : "(not an integer)"));
  s.trials = static_cast<int>(*n);

  if (const toml::node* c = t.get("checkpoint_every_s")) {
    const auto v = c->value<double>();
    if (!v || !(*v >= 0.0 && *v <= 1e6))
      throw ConfigError(
          fmt::format("{}: key 'checkpoint_every_s' is not allowed (allowed: real, "
                      "0 <= checkpoint_every_s <= 1e6 wall seconds; 0 = no "
                      "checkpoints)",
                      path));
    s.checkpoint_every_s = *v;
  }

  const fs::path file(path);
  s.name = file.stem().string();
  if (const toml::node* nm = t.get("name")) {
    const auto v = nm->value_exact<std::string>();
    if (!v) throw ConfigError(fmt::format("{}: key 'name' must be a string", path));
    s.name = *v;
  }
  fs::path db = fs::path(file).replace_extension(".db");
  if (const toml::node* d = t.get("db")) {
    const auto v = d->value_exact<std::string>();
    if (!v || v->empty()) throw ConfigError(fmt::format("{}: key 'db' must be a file path", path));
    db = fs::path(*v).is_absolute() ? fs::path(*v) : file.parent_path() / *v;
  }
  s.db_path = db.string();
  return s;
}

std::string config_difference(const nlohmann::json& stored, const nlohmann::json& requested,
                              const std::string& stored_label, const std::string& requested_label) {
  // Key-table order first, so the message names the key the user wrote (not a derived one).
  std::vector<std::string> keys = io::param_key_names();
  for (const auto* j : {&stored, &requested})
    for (const auto& [k, v] : j->items())
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  // A key the database lacks was added to the key table after it was made: the database ran
  // with that key's default, so a campaign file at the default asks for the same physics.
  // A key whose default changed the physics records the value those databases ran with
  // (KeySpec::legacy).
  nlohmann::json defaults = io::params_to_json(Params{});
  for (const auto& spec : io::param_keys())
    if (spec.legacy) std::visit([&](const auto& x) { defaults[spec.name] = x; }, *spec.legacy);
  for (const auto& k : keys) {
    const nlohmann::json b = requested.contains(k) ? requested[k] : nlohmann::json();
    const bool added_later = !stored.contains(k) && requested.contains(k) &&
                             io::find_param_key(k) && defaults.contains(k);
    if (added_later && b == defaults[k]) continue;
    if (added_later)
      return fmt::format("key '{}': {} predates the key (it ran with {}{}), {} has {}", k,
                         stored_label, io::find_param_key(k)->legacy ? "" : "the default ",
                         show(defaults[k]), requested_label, show(b));
    const nlohmann::json a = stored.contains(k) ? stored[k] : nlohmann::json();
    if (a != b)
      return fmt::format("key '{}': {} has {}, {} has {}", k, stored_label, show(a),
                         requested_label, show(b));
  }
  return {};
}

}  // namespace ys::campaign
