#include "airground/core/yaml_reader.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace airground {
namespace {

/// Parser events that are only counted: the documents of a text, without building them.
class DocumentCounter final : public YAML::EventHandler {
public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

std::string numberText(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

bool isFlowOrSpace(char c) { return c == ' ' || c == '\t' || c == '[' || c == '{' || c == ',' || c == ':'; }

/// Refuses a duplicated or empty key anywhere in the tree (yaml-cpp keeps both pairs of a
/// duplicated key; `node[key]` returns one of them). The text's nesting was bounded before
/// parsing, but an alias nests what its anchor holds: an alias inside its own anchor makes
/// yaml-cpp's tree a cycle (fuzzing found it), and aliases of aliases grow it exponentially.
/// So the walk stops past max_depth levels, or past `budget` nodes.
struct KeyWalk {
  const std::string& source;
  int max_depth;
  std::size_t budget;
};

void checkKeys(const YAML::Node& node, KeyWalk& walk, const std::string& path, int depth) {
  if (walk.budget-- == 0)
    throw YamlFailure{walk.source + ": aliases ('*') expand the tree past its limit of nodes"};
  if (depth > walk.max_depth) {
    const int line = node.Mark().line;
    throw YamlFailure{walk.source + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) +
                      ": an alias ('*') nests the tree deeper than " + std::to_string(walk.max_depth) +
                      " levels (an alias inside its own anchor?)"};
  }
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const YAML::Node& item : node) checkKeys(item, walk, path + "[" + std::to_string(i++) + "]", depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> seen;  // key → 0-based line
  for (const auto& kv : node) {
    const int line = kv.first.Mark().line;
    const std::string at = walk.source + ":" + std::to_string(line + 1) + ": ";
    if (!kv.first.IsScalar() || kv.first.Scalar().empty())
      throw YamlFailure{at + (path.empty() ? std::string("a key") : "a key in '" + path + "'") +
                        " is empty or not a name"};
    const std::string key = kv.first.Scalar();
    const std::string full = path.empty() ? escapedText(key) : path + "." + escapedText(key);
    if (auto [it, fresh] = seen.emplace(key, line); !fresh)
      throw YamlFailure{at + "field '" + full + "' is given twice (first on line " +
                        std::to_string(it->second + 1) + ")"};
    checkKeys(kv.second, walk, full, depth + 1);
  }
}

}  // namespace

std::string quotedValue(const std::string& text, std::size_t max_chars) {
  return "'" + escapedText(text, max_chars) + "'";
}

std::string escapedText(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t shown = 0;
  for (const char c : text) {
    if (shown == max_chars) {
      out += "...";
      break;
    }
    appendEscaped(out, c);
    ++shown;
  }
  return out;
}

int yamlNestingDepth(const std::string& text, int stop_at, int* deepest_line) {
  int deepest = 0;
  int flow = 0;
  int line = 1;  // of the text, 1-based
  if (deepest_line) *deepest_line = 0;
  // The deepest so far, and the line where it was first reached.
  const auto reach = [&](int depth) {
    if (depth <= deepest) return;
    deepest = depth;
    if (deepest_line) *deepest_line = line;
  };
  std::vector<std::size_t> indents;  // block indentation levels open at this point
  bool in_single = false, in_double = false;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n && deepest <= stop_at) {
    // At the start of a line.
    std::size_t indent = 0;
    while (i + indent < n && text[i + indent] == ' ') ++indent;
    std::size_t j = i + indent;
    const bool blank = j >= n || text[j] == '\n' || text[j] == '\r' || text[j] == '#';
    int line_depth = 0;
    if (!in_single && !in_double && flow == 0 && !blank) {
      while (!indents.empty() && indents.back() > indent) indents.pop_back();
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
      line_depth = static_cast<int>(indents.size());
      // "- - - x" opens one sequence per dash after the first (the line's own level).
      int dashes = 0;
      while (j + 1 < n && (text[j] == '-' || text[j] == '?') && (text[j + 1] == ' ' || text[j + 1] == '\t')) {
        ++dashes;
        j += 2;
        while (j < n && text[j] == ' ') ++j;
      }
      line_depth += std::max(0, dashes - 1);
    }
    for (; j < n && text[j] != '\n'; ++j) {
      const char c = text[j];
      const char before = j > i ? text[j - 1] : ' ';
      if (in_double) {
        if (c == '\\' && j + 1 < n && text[j + 1] != '\n') ++j;  // an escape, but not of the line break
        else if (c == '"') in_double = false;
        continue;
      }
      if (in_single) {
        if (c == '\'') in_single = false;
        continue;
      }
      if (c == '#' && (before == ' ' || before == '\t')) {
        while (j < n && text[j] != '\n') ++j;
        break;
      }
      if (c == '"' && isFlowOrSpace(before)) in_double = true;
      else if (c == '\'' && isFlowOrSpace(before)) in_single = true;
      else if (c == '[' || c == '{') reach(line_depth + ++flow);
      else if ((c == ']' || c == '}') && flow > 0) --flow;
    }
    reach(line_depth + flow);
    i = j + 1;
    ++line;
  }
  return deepest;
}

// --- YamlNode -------------------------------------------------------------------------

YamlNode::YamlNode(YAML::Node node, std::string source, std::string path, int key_line, const YamlLimits& limits)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)), key_line_(key_line), limits_(&limits) {}

int YamlNode::line() const {
  // An empty value's mark is the next token's line; its key's line is the one to show.
  if ((!node_.IsDefined() || node_.IsNull()) && key_line_ >= 0) return key_line_ + 1;
  if (node_.IsDefined() && node_.Mark().line >= 0) return node_.Mark().line + 1;
  return key_line_ + 1;
}

std::string YamlNode::where() const {
  const int l = line();
  return l > 0 ? source_ + ":" + std::to_string(l) : source_;
}

void YamlNode::fail(const std::string& problem) const {
  throw YamlFailure{where() + ": field '" + (path_.empty() ? std::string("(top level)") : path_) + "' " + problem};
}

std::string YamlNode::shown() const {
  if (node_.IsScalar()) return quotedValue(node_.Scalar());
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a map";
  return "nothing";
}

double YamlNode::number() const {
  if (!node_.IsScalar()) fail("must be a number, got " + shown());
  const std::string& s = node_.Scalar();
  // YAML's .nan/.inf in any case (OpenCV writes .Nan, .Inf), and C's nan/inf/infinity.
  std::string folded;
  for (const char c : s) folded += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::set<std::string> non_finite = {".nan", "nan", ".inf", "+.inf", "-.inf", "inf", "+inf", "-inf",
                                                   "infinity", "+infinity", "-infinity"};
  if (non_finite.count(folded)) fail("must be a finite number, got " + shown());
  // Decimal notation only: strtod would also take hex floats and "infinity".
  const bool decimal = !s.empty() && s.find_first_not_of("0123456789+-.eE") == std::string::npos &&
                       s.find_first_of("0123456789") != std::string::npos;
  if (!decimal) fail("must be a number, got " + shown());
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) fail("must be a number, got " + shown());
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0)) fail("must be a finite number, got " + shown());
  return v;
}

double YamlNode::number(double lo, double hi) const {
  const double v = number();
  if (!(v >= lo && v <= hi)) fail("must be in [" + numberText(lo) + ", " + numberText(hi) + "], got " + shown());
  return v;
}

long long YamlNode::integer(long long lo, long long hi) const {
  if (!node_.IsScalar()) fail("must be an integer, got " + shown());
  const std::string& s = node_.Scalar();
  const std::size_t digits = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (s.size() == digits || s.find_first_not_of("0123456789", digits) != std::string::npos)
    fail("must be an integer, got " + shown());
  errno = 0;
  const long long v = std::strtoll(s.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi)
    fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + shown());
  return v;
}

std::uint64_t YamlNode::unsignedInteger() const {
  if (!node_.IsScalar()) fail("must be a non-negative integer, got " + shown());
  const std::string& s = node_.Scalar();
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    fail("must be a non-negative integer, got " + shown());
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE) fail("must be a non-negative integer up to 18446744073709551615, got " + shown());
  return v;
}

bool YamlNode::boolean() const {
  bool v = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, v)) fail("must be true or false, got " + shown());
  return v;
}

std::string YamlNode::string(std::size_t max_chars) const {
  if (!node_.IsScalar()) fail("must be a string, got " + shown());
  const std::size_t limit = max_chars ? max_chars : limits_->max_string;
  if (node_.Scalar().size() > limit)
    fail("must be at most " + std::to_string(limit) + " characters, got " + std::to_string(node_.Scalar().size()));
  return node_.Scalar();
}

std::vector<YamlNode> YamlNode::list(std::size_t min_size, std::size_t max_size) const {
  if (!node_.IsSequence()) fail("must be a list, got " + shown());
  if (node_.size() < min_size || node_.size() > max_size) {
    std::string range = max_size == std::numeric_limits<std::size_t>::max()
                            ? "at least " + std::to_string(min_size)
                            : min_size == max_size ? std::to_string(min_size)
                                                   : std::to_string(min_size) + " to " + std::to_string(max_size);
    fail("must be a list of " + range + " elements, got " + std::to_string(node_.size()));
  }
  std::vector<YamlNode> items;
  items.reserve(node_.size());
  std::size_t i = 0;
  for (const YAML::Node& item : node_)
    items.emplace_back(item, source_, path_ + "[" + std::to_string(i++) + "]", line() - 1, *limits_);
  return items;
}

std::vector<double> YamlNode::numbers(std::size_t size, double lo, double hi) const {
  if (!node_.IsSequence() || node_.size() != size)
    fail("must be a list of " + std::to_string(size) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " elements" : shown()));
  std::vector<double> values;
  for (const YamlNode& item : list()) values.push_back(item.number(lo, hi));
  return values;
}

YamlMap YamlNode::map() const { return YamlMap(*this); }

// --- YamlMap --------------------------------------------------------------------------

YamlMap::YamlMap(const YamlNode& node) : node_(node) {
  if (!node_.isMap()) node_.fail("must be a map, got " + node_.shown());
}

std::string YamlMap::pathOf(const std::string& key) const {
  // A key the user wrote (an unknown one) may hold anything, a carriage return included.
  return node_.path().empty() ? escapedText(key) : node_.path() + "." + escapedText(key);
}

bool YamlMap::has(const std::string& key) const {
  for (const auto& kv : node_.raw())
    if (kv.first.Scalar() == key) return true;
  return false;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> keys;
  for (const auto& kv : node_.raw()) keys.push_back(kv.first.Scalar());
  return keys;
}

YamlNode YamlMap::child(const std::string& key) const {
  for (const auto& kv : node_.raw())
    if (kv.first.Scalar() == key) return YamlNode(kv.second, node_.source(), pathOf(key), kv.first.Mark().line, *node_.limits_);
  return YamlNode(YAML::Node(YAML::NodeType::Undefined), node_.source(), pathOf(key), node_.line() - 1, *node_.limits_);
}

YamlNode YamlMap::get(const std::string& key) {
  read_.insert(key);
  YamlNode value = child(key);
  if (!has(key)) value.fail("is missing");
  return value;
}

std::optional<YamlNode> YamlMap::optional(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return get(key);
}

double YamlMap::number(const std::string& key, double lo, double hi, double fallback) {
  return has(key) ? number(key, lo, hi) : fallback;
}

long long YamlMap::integer(const std::string& key, long long lo, long long hi, long long fallback) {
  return has(key) ? integer(key, lo, hi) : fallback;
}

bool YamlMap::boolean(const std::string& key, bool fallback) { return has(key) ? boolean(key) : fallback; }

std::string YamlMap::string(const std::string& key, const std::string& fallback, std::size_t max_chars) {
  return has(key) ? string(key, max_chars) : fallback;
}

std::optional<YamlMap> YamlMap::optionalMap(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return map(key);
}

void YamlMap::fail(const std::string& key, const std::string& problem) const { child(key).fail(problem); }

void YamlMap::finish() const {
  for (const auto& kv : node_.raw()) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key))
      YamlNode(kv.first, node_.source(), pathOf(key), kv.first.Mark().line, *node_.limits_).fail("is not a known field");
  }
}

// --- YamlDocument ---------------------------------------------------------------------

YamlDocument::YamlDocument(YAML::Node root, std::string source, const YamlLimits& limits)
    : root_(std::move(root)), source_(std::move(source)), limits_(std::make_shared<YamlLimits>(limits)) {}

Result<YamlDocument> YamlDocument::parse(const std::string& text, const std::string& source, const YamlLimits& limits) {
  if (int line = 0; yamlNestingDepth(text, limits.max_depth, &line) > limits.max_depth)
    return makeError(source + ":" + std::to_string(line) + ": lists and maps nested deeper than " +
                     std::to_string(limits.max_depth) + " levels");
  std::vector<YAML::Node> documents;
  try {
    // Count the documents first, with a handler that builds nothing, and stop past the
    // limit: on some malformed texts yaml-cpp 0.7's parser returns one more empty document
    // forever (fuzzing found it: a ViSP camera XML that starts with "%YAML").
    {
      std::istringstream stream(text);
      YAML::Parser parser(stream);
      DocumentCounter counter;
      int count = 0;
      while (parser.HandleNextDocument(counter)) {
        if (++count > limits.max_documents)
          return makeError(source + ": more than " + std::to_string(limits.max_documents) +
                           " YAML documents, or a malformed directive (a line starting with '%')");
      }
    }
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's message may quote the offending raw character (a newline, \x01 ...).
    return makeError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + escapedText(e.msg, 200));
  } catch (const std::exception& e) {  // e.g. bad_alloc on a hostile text
    return makeError(source + ": not valid YAML: " + escapedText(e.what(), 200));
  }
  if (documents.empty()) return makeError(source + ": empty file");
  if (documents.size() > 1 && limits.merge_documents) {
    YAML::Node merged(YAML::NodeType::Map);
    for (const YAML::Node& document : documents) {
      if (!document.IsMap()) {
        const int line = document.Mark().line;
        return makeError(source + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) +
                         ": a document that is not a map");
      }
      for (const auto& kv : document) merged.force_insert(kv.first, kv.second);  // keeps their lines
    }
    documents = {merged};
  }
  if (documents.size() > 1) {
    const int line = documents[1].Mark().line;
    return makeError(source + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) +
                     ": a second YAML document (after '---'); a file holds one");
  }
  try {
    // A text of n bytes holds fewer than n nodes of its own; aliases may reuse them.
    KeyWalk walk{source, limits.max_depth, 16 * text.size() + 4096};
    checkKeys(documents[0], walk, "", 0);
  } catch (const YamlFailure& failure) {
    return makeError(failure.message);
  }
  return YamlDocument(documents[0], source, limits);
}

Result<YamlDocument> YamlDocument::load(const std::string& path, const YamlLimits& limits) {
  Result<std::string> text = readInputFile(path, limits.max_bytes);
  if (!text) return text.error();
  return parse(*text, path, limits);
}

YamlNode YamlDocument::root() const { return YamlNode(root_, source_, "", -1, *limits_); }

}  // namespace airground
