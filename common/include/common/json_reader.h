#pragma once

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace asl {

class JsonObject;
class JsonArray;

/// A read-only view of one JSON value that knows where it came from: the source (usually a file
/// name) and its JSON path (`obstacles[3].size[0]`). Every accessor checks the type and throws
/// `InputError("<source>: <path>: <what is wrong> (<fix>)")`.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, std::string source, std::string path);

  double AsNumber() const;      ///< any finite JSON number
  long long AsInteger() const;  ///< a JSON integer (1, not 1.5)
  bool AsBool() const;
  std::string AsString() const;
  JsonObject AsObject() const;  ///< @throws unless an object
  JsonArray AsArray() const;    ///< @throws unless an array
  /// An array of exactly `count` finite numbers (count < 0: any length).
  std::vector<double> AsNumbers(int count = -1) const;

  bool is_null() const { return value_->is_null(); }
  bool is_object() const { return value_->is_object(); }
  bool is_array() const { return value_->is_array(); }
  bool is_string() const { return value_->is_string(); }
  const nlohmann::json& raw() const { return *value_; }
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }

  /// Throws `InputError` for this value: "<source>: <path>: <message>".
  [[noreturn]] void Fail(std::string_view message) const;

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

/// A JSON object whose keys are consumed one by one; `Finish()` then rejects every key that was
/// not consumed, so a misspelt key is an error rather than a silently ignored setting.
class JsonObject {
 public:
  JsonObject(const nlohmann::json& value, std::string source, std::string path);

  bool Has(std::string_view key) const;
  /// The value at `key`; @throws when missing ("missing required key").
  JsonValue Get(std::string_view key);
  /// Convenience accessors; the forms with a default return it when the key is absent.
  double Number(std::string_view key);
  double Number(std::string_view key, double default_value);
  long long Integer(std::string_view key);
  long long Integer(std::string_view key, long long default_value);
  bool Bool(std::string_view key, bool default_value);
  std::string String(std::string_view key);
  std::string String(std::string_view key, const std::string& default_value);
  std::vector<double> Numbers(std::string_view key, int count = -1);
  JsonObject Object(std::string_view key);
  JsonArray Array(std::string_view key);

  /// @throws InputError for the first key that no accessor consumed, listing the known keys.
  void Finish(const std::vector<std::string>& known_keys = {}) const;

  /// Throws `InputError` for `key` of this object: "<source>: <path>.<key>: <message>".
  [[noreturn]] void Fail(std::string_view key, std::string_view message) const;
  std::string PathOf(std::string_view key) const;
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

/// A JSON array with element access by index, paths `name[i]`.
class JsonArray {
 public:
  JsonArray(const nlohmann::json& value, std::string source, std::string path);
  size_t size() const { return value_->size(); }
  JsonValue operator[](size_t index) const;
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

/// Parses JSON text. @throws InputError "<source>: line L, column C: <parser message>".
nlohmann::json ParseJsonText(std::string_view text, const std::string& source);

}  // namespace asl
