#include "thicket/framework/parameter_binding.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace thicket {

std::string default_text(double value) {
  // Powers of ten as scientists write them in a scene ("1e4", "1e-3"), whose value 1e4 also
  // is; everything else in the shortest form that reads back bitwise (std::to_chars).
  if (value > 0.0) {
    const double exponent = std::round(std::log10(value));
    if (std::abs(exponent) >= 3.0 && std::pow(10.0, exponent) == value) {
      std::string text("1e");
      text.append(std::to_string(static_cast<int>(exponent)));
      if (std::stod(text) == value) return text;
    }
  }
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;  // 32 characters hold any double's shortest form
  std::string text(buffer, end);
  // "2.5e+06" -> "2.5e6", "1e-07" -> "1e-7": the exponent as a person writes it.
  const std::size_t e = text.find('e');
  if (e != std::string::npos) {
    const int power = std::stoi(text.substr(e + 1));
    text.resize(e + 1);
    text.append(std::to_string(power));
  }
  return text;
}

std::string default_text(std::int64_t value) { return std::to_string(value); }

std::string default_text(bool value) { return value ? "true" : "false"; }

std::string default_text(const std::vector<double>& values) {
  std::string text("[");
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) text.append(", ");
    text.append(default_text(values[k]));
  }
  text.append("]");
  return text;
}

std::string default_text(const Vec3& value) {
  return default_text(std::vector<double>{value.x(), value.y(), value.z()});
}

}  // namespace thicket
