#pragma once
// The one strict reader of the YAML files the project reads (world files, dataset.yaml,
// extrinsics, pose pairs, OpenCV camera and dictionary files). Every problem is one line
// "SOURCE:LINE: field 'PATH' PROBLEM" naming the file, the line and the field, e.g.
//   w.yaml:12: field 'camera.width' must be an integer, got 'wide'
//   w.yaml:9: field 'lidar.rate' must be in [0.01, 1000], got 1e-12
// What yaml-cpp lets through is refused here: a duplicated key (yaml-cpp keeps both pairs
// and `node[key]` silently returns one of them), a second document, an empty key, NaN and
// infinities, numbers out of a field's range, keys nobody reads, text nested deeper than
// YamlLimits::max_depth (checked on the text before parsing: a parser recursing 100 000
// levels overflows the stack). Values are quoted on one line, shortened when long.
//
// Readers are written as functions of a YamlMap that throw YamlFailure through the reader
// calls; readYaml() catches it, so nothing is thrown across a library's API.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "airground/core/input_file.h"
#include "airground/core/result.h"

namespace airground {

struct YamlLimits {
  std::uintmax_t max_bytes = kMaxTextInputBytes;
  /// Deepest nesting of lists and maps accepted (flow brackets and block indentation).
  int max_depth = 64;
  /// Longest string value accepted by YamlNode::string() unless a field says otherwise.
  std::size_t max_string = 4096;
  /// Read every document and merge their top-level maps, as cv::FileStorage does (its APPEND
  /// mode writes each append as a new document); a key in two documents is a duplicate.
  /// Otherwise a second document is refused.
  bool merge_documents = false;
  /// Most documents a text may hold (counted before they are built): yaml-cpp 0.7's LoadAll
  /// never ends on some malformed directives ("%YAML<?xml …"), producing empty documents
  /// until memory runs out.
  int max_documents = 64;
};

/// The error a reader throws; readYaml turns it into an Error. Only thrown inside readYaml.
struct YamlFailure {
  std::string message;
};

/// Text of the user's or a library's for an error message: on one line (newlines and other
/// control characters escaped as \n, \xNN), at most `max_chars` characters ("..." when cut).
std::string escapedText(const std::string& text, std::size_t max_chars = 60);

/// escapedText in single quotes: a value as it was written.
std::string quotedValue(const std::string& text, std::size_t max_chars = 60);

class YamlMap;

/// One value of a document, with the path and line that name it in errors.
class YamlNode {
public:
  YamlNode(YAML::Node node, std::string source, std::string path, int key_line, const YamlLimits& limits);

  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  /// 1-based line of the value (of its key when the value is empty).
  int line() const;
  /// "SOURCE:LINE".
  std::string where() const;
  /// Throws "SOURCE:LINE: field 'PATH' PROBLEM".
  [[noreturn]] void fail(const std::string& problem) const;

  bool isNull() const { return node_.IsNull(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool isList() const { return node_.IsSequence(); }
  bool isMap() const { return node_.IsMap(); }
  const std::string& tag() const { return node_.Tag(); }
  /// 'text' for a scalar, "a list", "a map" or "nothing".
  std::string shown() const;

  /// A finite number (NaN, infinities and numbers beyond a double refused).
  double number() const;
  /// A finite number in [lo, hi].
  double number(double lo, double hi) const;
  /// An integer in [lo, hi] (decimal digits with an optional sign).
  long long integer(long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max()) const;
  /// A non-negative integer up to 2^64 - 1 (seeds).
  std::uint64_t unsignedInteger() const;
  bool boolean() const;
  /// A scalar of at most max_chars characters (YamlLimits::max_string when 0).
  std::string string(std::size_t max_chars = 0) const;
  /// The elements of a list of min_size to max_size elements.
  std::vector<YamlNode> list(std::size_t min_size = 0,
                             std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;
  /// A list of exactly `size` finite numbers, each in [lo, hi].
  std::vector<double> numbers(std::size_t size, double lo = -std::numeric_limits<double>::max(),
                              double hi = std::numeric_limits<double>::max()) const;
  YamlMap map() const;

  const YAML::Node& raw() const { return node_; }

private:
  friend class YamlMap;
  YAML::Node node_;
  std::string source_;
  std::string path_;
  int key_line_;  ///< 0-based line of the key naming this value, -1 if none
  const YamlLimits* limits_;
};

/// A YAML map read field by field; finish() refuses the keys nobody read.
class YamlMap {
public:
  explicit YamlMap(const YamlNode& node);  // fails unless node is a map

  const YamlNode& node() const { return node_; }
  std::string pathOf(const std::string& key) const;
  bool has(const std::string& key) const;
  /// The keys, in file order.
  std::vector<std::string> keys() const;

  /// A required field (fails "is missing" at the map's line) and marks it read.
  YamlNode get(const std::string& key);
  std::optional<YamlNode> optional(const std::string& key);

  double number(const std::string& key, double lo, double hi) { return get(key).number(lo, hi); }
  double number(const std::string& key, double lo, double hi, double fallback);
  long long integer(const std::string& key, long long lo, long long hi) { return get(key).integer(lo, hi); }
  long long integer(const std::string& key, long long lo, long long hi, long long fallback);
  bool boolean(const std::string& key) { return get(key).boolean(); }
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, std::size_t max_chars = 0) { return get(key).string(max_chars); }
  std::string string(const std::string& key, const std::string& fallback, std::size_t max_chars = 0);
  YamlMap map(const std::string& key) { return get(key).map(); }
  std::optional<YamlMap> optionalMap(const std::string& key);

  /// Throws at the line of `key` (of the map when absent): "field 'PATH.KEY' PROBLEM".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  /// Refuses the first key that was not read.
  void finish() const;

private:
  YamlNode child(const std::string& key) const;
  YamlNode node_;
  std::set<std::string> read_;
};

/// A parsed document, checked for depth, duplicate and empty keys, and a single document.
class YamlDocument {
public:
  static Result<YamlDocument> parse(const std::string& text, const std::string& source,
                                    const YamlLimits& limits = {});
  /// Reads the file through readInputFile, then parse.
  static Result<YamlDocument> load(const std::string& path, const YamlLimits& limits = {});

  YamlNode root() const;
  const YamlLimits& limits() const { return *limits_; }

private:
  YamlDocument(YAML::Node root, std::string source, const YamlLimits& limits);
  YAML::Node root_;
  std::string source_;
  std::shared_ptr<YamlLimits> limits_;  // YamlNodes point at it; stable across moves
};

/// The deepest nesting of the text's flow brackets and block indentation levels, without
/// parsing it (comments and quoted strings skipped); stops counting past `stop_at`. With
/// `deepest_line`, the 1-based line where that depth is first reached (0 for an empty text):
/// the line an error past the limit names.
int yamlNestingDepth(const std::string& text, int stop_at, int* deepest_line = nullptr);

/// Runs `read` (which reads through YamlNode/YamlMap and may throw YamlFailure) and returns
/// its value, or the failure's message as an Error.
template <class T>
Result<T> readYaml(const std::function<T()>& read) {
  try {
    return read();
  } catch (const YamlFailure& failure) {
    return makeError(failure.message);
  }
}

/// Loads `path` and reads its root map with `read`.
template <class T, class F>
Result<T> readYamlFile(const std::string& path, F&& read, const YamlLimits& limits = {}) {
  Result<YamlDocument> document = YamlDocument::load(path, limits);
  if (!document) return document.error();
  return readYaml<T>([&]() -> T {
    YamlMap top(document->root());
    return read(top);
  });
}

}  // namespace airground
