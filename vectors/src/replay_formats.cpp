// The replay report for CI: JUnit XML and JSON (replay.hpp).
#include <boost/json.hpp>
#include <map>

#include "magfx/vectors/replay.hpp"

namespace magfx::vectors {

namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (const char c : s) switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\n':
        o += "&#10;";
        break;
      default:
        o += c;
    }
  return o;
}

/// The cases by check, in the order the checks first appear.
std::vector<std::pair<std::string, std::vector<const replay_case*>>> by_check(
    const replay_report& r) {
  std::vector<std::pair<std::string, std::vector<const replay_case*>>> suites;
  for (const replay_case& c : r.cases) {
    auto it = std::find_if(suites.begin(), suites.end(),
                           [&](const auto& s) { return s.first == c.check; });
    if (it == suites.end()) it = suites.insert(suites.end(), {c.check, {}});
    it->second.push_back(&c);
  }
  return suites;
}

/// Problems no case carries (e.g. the fixed model could not be built).
std::vector<std::string> loose_problems(const replay_report& r) {
  std::vector<std::string> loose;
  for (const std::string& p : r.problems) {
    bool carried = false;
    for (const replay_case& c : r.cases) carried = carried || c.failure == p;
    if (!carried) loose.push_back(p);
  }
  return loose;
}

}  // namespace

std::string replay_junit(const replay_report& r) {
  const auto suites = by_check(r);
  const auto loose = loose_problems(r);
  std::size_t tests = loose.empty() ? 0 : 1, failures = loose.empty() ? 0 : 1;
  for (const replay_case& c : r.cases) {
    ++tests;
    failures += c.failure.empty() ? 0U : 1U;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"magfx replay " + xml_escape(r.vectors_dir) + "\" tests=\"" +
       std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\">\n";
  const auto testcase = [&](const std::string& suite, const std::string& name,
                            const std::string& failure) {
    x += "    <testcase classname=\"magfx replay." + xml_escape(suite) + "\" name=\"" +
         xml_escape(name) + "\"";
    if (failure.empty()) {
      x += "/>\n";
      return;
    }
    x += ">\n      <failure message=\"" + xml_escape(failure) + "\">" + xml_escape(failure) +
         "</failure>\n    </testcase>\n";
  };
  for (const auto& [check, cases] : suites) {
    std::size_t f = 0;
    for (const replay_case* c : cases) f += c->failure.empty() ? 0U : 1U;
    x += "  <testsuite name=\"" + xml_escape(check) + "\" tests=\"" + std::to_string(cases.size()) +
         "\" failures=\"" + std::to_string(f) + "\">\n";
    for (const replay_case* c : cases) testcase(check, c->name, c->failure);
    x += "  </testsuite>\n";
  }
  if (!loose.empty()) {
    std::string all;
    for (const std::string& p : loose) all += (all.empty() ? "" : "\n") + p;
    x += "  <testsuite name=\"folder\" tests=\"1\" failures=\"1\">\n";
    testcase("folder", "folder", all);
    x += "  </testsuite>\n";
  }
  x += "</testsuites>\n";
  return x;
}

std::string replay_json(const replay_report& r) {
  namespace json = boost::json;
  json::array cases;
  for (const replay_case& c : r.cases) {
    json::object o{{"check", c.check}, {"name", c.name}, {"ok", c.failure.empty()}};
    if (!c.failure.empty()) o["failure"] = c.failure;
    if (c.first) {
      const mismatch& m = *c.first;
      json::array bits;
      if (m.found != ~std::uint64_t{0})
        for (int b = 0; b < 64; ++b)
          if (((m.expected ^ m.found) >> b) & 1U) bits.push_back(b);
      o["first_mismatch"] = {
          {"record", m.record}, {"file", m.file},   {"line", m.line},
          {"column", m.column}, {"stage", m.stage}, {"expected", m.expected},
          {"found", m.found},   {"bits", bits},     {"records_differing", m.mismatched_records}};
    }
    cases.push_back(std::move(o));
  }
  json::array problems, checked;
  for (const std::string& p : r.problems) problems.push_back(json::string(p));
  for (const std::string& c : r.checked) checked.push_back(json::string(c));
  const json::object doc{{"vectors", r.vectors_dir}, {"records", r.records}, {"ok", r.ok()},
                         {"checked", checked},       {"problems", problems}, {"cases", cases}};
  return json::serialize(doc) + "\n";
}

}  // namespace magfx::vectors
