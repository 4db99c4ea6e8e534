#include "args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "service.h"

namespace bodynav::app {

Result<Args> Args::parse(int argc, char** argv, int first, const std::set<std::string>& keys,
                         const std::set<std::string>& flags) {
  Args a;
  for (int i = first; i < argc; ++i) {
    std::string s = argv[i];
    if (s.rfind("--", 0) == 0 && s.size() > 2) {
      std::string k = s.substr(2), v;
      const auto eq = k.find('=');
      bool inline_value = false;
      if (eq != std::string::npos) {
        v = k.substr(eq + 1);
        k = k.substr(0, eq);
        inline_value = true;
      }
      if (flags.count(k)) {
        if (inline_value) return makeError("option --" + k + " takes no value");
        a.flags_.insert(k);
      } else if (keys.count(k)) {
        if (!inline_value) {
          if (i + 1 >= argc) return makeError("option --" + k + " needs a value");
          v = argv[++i];
        }
        a.values_[k] = v;
      } else {
        return makeError("unknown option --" + k + " (see --help)");
      }
    } else {
      a.positional_.push_back(s);
    }
  }
  return a;
}

std::string Args::get(const std::string& k, const std::string& fallback) const {
  auto it = values_.find(k);
  return it == values_.end() ? fallback : it->second;
}

int fail(const std::string& message) {
  // One line, whatever the message holds (library messages can carry newlines).
  const std::string line = message.substr(0, message.find('\n'));
  logLine(LogPriority::Err, "%s", line.c_str());
  return 1;
}

Result<long> parseInteger(const std::string& what, const std::string& s, long min, long max) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE)
    return makeError(what + ": '" + s + "' is not an integer");
  if (v < min || v > max)
    return makeError(what + ": " + s + " is out of range [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return v;
}

Result<double> parseNumber(const std::string& what, const std::string& s, double min, double max) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    return makeError(what + ": '" + s + "' is not a number");
  if (v < min || v > max) return makeError(what + ": " + s + " is out of range");
  return v;
}

}  // namespace bodynav::app
