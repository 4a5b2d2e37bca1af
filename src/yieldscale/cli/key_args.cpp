#include <algorithm>

#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"

namespace ys::cli {

KeyArgs parse_key_args(const std::vector<std::string>& args,
                       const std::vector<std::string>& flag_options,
                       const std::vector<std::string>& bool_options) {
  KeyArgs out;
  std::vector<std::pair<std::string, std::string>>
      seen;  // key, value: a key given twice is refused
  auto is_in = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      if (!out.config_file.empty())
        throw io::ConfigError("command line: more than one configuration file given ('" +
                              out.config_file + "' and '" + a + "')");
      out.config_file = a;
      continue;
    }
    std::string key = a.substr(2), value;
    const auto eq = key.find('=');
    const bool has_eq = eq != std::string::npos;
    if (has_eq) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    auto once = [&](const std::string& v) {
      for (const auto& [k, old] : seen)
        if (k == key)
          throw io::ConfigError("command line: option '--" + key + "' given twice ('" + old +
                                "' and '" + v + "'); give it once");
      seen.emplace_back(key, v);
    };
    if (is_in(bool_options, key)) {
      once(has_eq ? value : "true");
      out.options.emplace_back(key, has_eq ? value : "true");
      continue;
    }
    const bool is_option = is_in(flag_options, key);
    if (!is_option && !io::find_param_key(key)) {
      std::vector<std::string> valid = io::param_key_names();
      valid.insert(valid.end(), flag_options.begin(), flag_options.end());
      valid.insert(valid.end(), bool_options.begin(), bool_options.end());
      throw io::ConfigError("command line: unknown option '--" + key + "' (did you mean '--" +
                            io::closest(key, valid) + "'?)");
    }
    if (!has_eq) {
      if (i + 1 >= args.size())
        throw io::ConfigError("command line: option '--" + key + "' needs a value");
      value = args[++i];
    }
    once(value);
    (is_option ? out.options : out.keys).emplace_back(key, value);
  }
  return out;
}

}  // namespace ys::cli
