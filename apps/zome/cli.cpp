#include "cli.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "zome/error.hpp"

namespace zome::cli {

void error(const std::string& msg) {
  std::string one = msg;
  for (char& c : one)
    if (c == '\n') c = ' ';
  std::cerr << "zome: error: " << one << "\n";
}

Args::Args(int argc, char** argv, std::string usage, std::vector<OptionSpec> specs, int minPositional,
           int maxPositional)
    : usage_(std::move(usage)), specs_(std::move(specs)) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      printHelp();
      done_ = true;
      return;
    }
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit((unsigned char)a[1]) || a[1] == '.'))) {
      std::string name = a, inlineValue;
      bool hasInline = false;
      if (auto eq = a.find('='); eq != std::string::npos) {
        name = a.substr(0, eq);
        inlineValue = a.substr(eq + 1);
        hasInline = true;
      }
      const OptionSpec* spec = nullptr;
      for (const auto& s : specs_)
        if (s.name == name) spec = &s;
      if (!spec) {
        error("unknown option '" + name + "' (see '" + std::string(argv[0]) + " --help')");
        ok_ = false;
        return;
      }
      if (spec->valueName.empty()) {
        values_[name] = "1";
      } else if (hasInline) {
        values_[name] = inlineValue;
      } else if (i + 1 < argc) {
        values_[name] = argv[++i];
      } else {
        error("option '" + name + "' needs a value " + spec->valueName);
        ok_ = false;
        return;
      }
    } else {
      positional_.push_back(a);
    }
  }
  if ((int)positional_.size() < minPositional || (int)positional_.size() > maxPositional) {
    error("wrong number of arguments; usage: " + usage_);
    ok_ = false;
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

double parseNumber(const std::string& text, const std::string& what) {
  try {
    size_t used = 0;
    double d = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(d)) throw std::invalid_argument("x");
    return d;
  } catch (const std::exception&) {
    throw OptionsError(what + " expects a finite number, got '" + text + "'");
  }
}

std::optional<double> Args::number(const std::string& name) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  return parseNumber(*v, name);
}

std::optional<long long> Args::integer(const std::string& name) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  try {
    size_t used = 0;
    long long n = std::stoll(*v, &used);
    if (used != v->size()) throw std::invalid_argument("x");
    return n;
  } catch (const std::exception&) {
    throw OptionsError(name + " expects a whole number, got '" + *v + "'");
  }
}

void Args::printHelp() const {
  std::cout << "usage: " << usage_ << "\n";
  if (specs_.empty()) return;
  std::cout << "\noptions:\n";
  for (const auto& s : specs_) {
    std::string left = "  " + s.name + (s.valueName.empty() ? "" : " " + s.valueName);
    if (left.size() < 28) left.resize(28, ' ');
    else left += "  ";
    std::cout << left << s.help << "\n";
  }
  std::cout << "  -h, --help                  show this help\n";
}

}  // namespace zome::cli
