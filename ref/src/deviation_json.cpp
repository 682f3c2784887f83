// Deviation model JSON reading and writing.
#include "magfx/ref/deviation_json.hpp"

#include <boost/json.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "magfx/ref/json_reader.hpp"

namespace magfx::ref {

namespace {
constexpr const char* keys[5] = {"A", "B", "C", "D", "E"};
}

std::string deviation_to_json(const deviation_model& m) {
  std::ostringstream os;
  os.precision(17);
  os << "{\n  \"A\": " << m.A << ",\n  \"B\": " << m.B << ",\n  \"C\": " << m.C
     << ",\n  \"D\": " << m.D << ",\n  \"E\": " << m.E << "\n}\n";
  return os.str();
}

deviation_model parse_deviation_json(const std::string& text, const std::string& name) {
  const boost::json::value v = parse_json(text, name);
  if (!v.is_object()) throw std::runtime_error(name + ": expected a JSON object with keys A..E");
  const json_reader rd(name);
  double c[5];
  for (int i = 0; i < 5; ++i) c[i] = rd.finite_number(v.as_object(), keys[i]);
  return {c[0], c[1], c[2], c[3], c[4]};
}

deviation_model read_deviation_json(const std::string& path) {
  return parse_deviation_json(read_text_file(path), path);
}

}  // namespace magfx::ref
