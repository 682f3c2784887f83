// Deviation model JSON reading and writing.
#include "magfx/ref/deviation_json.hpp"

#include <boost/json.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace magfx::ref {

namespace {
constexpr const char* keys[5] = {"A", "B", "C", "D", "E"};
}

std::string deviation_to_json(const DeviationModel& m) {
  std::ostringstream os;
  os.precision(17);
  os << "{\n  \"A\": " << m.A << ",\n  \"B\": " << m.B << ",\n  \"C\": " << m.C
     << ",\n  \"D\": " << m.D << ",\n  \"E\": " << m.E << "\n}\n";
  return os.str();
}

DeviationModel parse_deviation_json(const std::string& text, const std::string& name) {
  boost::system::error_code ec;
  const boost::json::value v = boost::json::parse(text, ec);
  if (ec) throw std::runtime_error(name + ": not valid JSON: " + ec.message());
  if (!v.is_object()) throw std::runtime_error(name + ": expected a JSON object with keys A..E");
  const boost::json::object& o = v.as_object();
  double c[5];
  for (int i = 0; i < 5; ++i) {
    const boost::json::value* x = o.if_contains(keys[i]);
    if (x == nullptr) throw std::runtime_error(name + ": key '" + keys[i] + "': missing");
    if (!x->is_number())
      throw std::runtime_error(name + ": key '" + keys[i] +
                               "': not a number: " + boost::json::serialize(*x));
    c[i] = x->to_number<double>();
    if (!std::isfinite(c[i]))
      throw std::runtime_error(name + ": key '" + keys[i] + "': not a finite number");
  }
  return {c[0], c[1], c[2], c[3], c[4]};
}

DeviationModel read_deviation_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_deviation_json(ss.str(), path);
}

}  // namespace magfx::ref
