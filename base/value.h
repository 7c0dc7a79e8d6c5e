#pragma once
// A USD value as authored in a text layer.
//
// Numbers of every numeric type (bool, int, half, float, double, vectors, matrices,
// quaternions, colors, points, ...) are kept as doubles; the type name says how they group.
// Strings, tokens and asset paths are kept as text. Arrays are flat: element i of a
// `float3[]` is numbers[3*i .. 3*i+2].

#include <atomic>
#include <cstddef>
#include <functional>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace hds {

class Value;
using Dictionary = std::map<std::string, Value>;

// Numbers decoded on first use, once for all copies of the value: the large arrays of a
// binary layer, so that opening a stage does not convert every time sample of every array
// (a render reads the samples it draws). `decode` must not fail: the reader checks the bytes
// it will read before it defers them.
class DeferredNumbers {
 public:
  DeferredNumbers(size_t count, std::function<void(std::vector<double>&)> decode)
      : count_(count), decode_(std::move(decode)) {}
  const std::vector<double>& Get() const;
  size_t size() const { return count_; }
  bool decoded() const { return decoded_.load(); }

 private:
  size_t count_;
  std::function<void(std::vector<double>&)> decode_;
  mutable std::once_flag once_;
  mutable std::vector<double> numbers_;
  mutable std::atomic<bool> decoded_{false};
};

class Value {
 public:
  enum class Kind {
    Empty,       // nothing authored
    Blocked,     // `None`: a value block
    Number,      // any numeric scalar, vector, matrix or quaternion (or array of them)
    Text,        // string, token or asset (or array of them)
    Dictionary,  // `dictionary` / metadata dictionaries
  };

  Value() = default;
  static Value Blocked();
  static Value Number(std::string typeName, double v);
  static Value Numbers(std::string typeName, std::vector<double> v, bool isArray);
  // An array whose numbers are decoded on first use (see DeferredNumbers).
  static Value DeferredArray(std::string typeName, std::shared_ptr<const DeferredNumbers> numbers);
  static Value Text(std::string typeName, std::string s);
  static Value Texts(std::string typeName, std::vector<std::string> s, bool isArray);
  static Value Dict(Dictionary d);

  Kind kind() const { return kind_; }
  bool IsEmpty() const { return kind_ == Kind::Empty; }
  bool IsBlocked() const { return kind_ == Kind::Blocked; }
  bool HasValue() const { return kind_ != Kind::Empty && kind_ != Kind::Blocked; }
  // Scalar type name without "[]": "float3", "token", "matrix4d", "asset", ...
  const std::string& typeName() const { return typeName_; }
  bool isArray() const { return isArray_; }

  // Numbers per element from the type name: 1, 2, 3, 4 (also quaternions), 4/9/16 (matrices).
  int TupleSize() const;
  // Elements: array length, or 1 for a scalar (0 when empty/blocked).
  size_t Count() const;

  const std::vector<double>& numbers() const { return deferred_ ? deferred_->Get() : numbers_; }
  // False only for a deferred array not read yet (for tests and statistics).
  bool NumbersDecoded() const { return !deferred_ || deferred_->decoded(); }
  // The index of the first element with a NaN or infinite number, or -1 when all are finite
  // (and for values that are not numeric).
  long FirstNonFiniteElement() const;
  const std::vector<std::string>& strings() const { return strings_; }
  const Dictionary& dictionary() const;

  // Typed reads. A read of the wrong kind returns the fallback; Is*() tell first.
  bool IsNumeric() const { return kind_ == Kind::Number; }
  bool IsText() const { return kind_ == Kind::Text; }
  double AsDouble(double fallback = 0.0) const;
  int AsInt(int fallback = 0) const;
  bool AsBool(bool fallback = false) const;
  std::string AsString(const std::string& fallback = "") const;  // first string / token / asset
  glm::dvec2 AsVec2(glm::dvec2 fallback = glm::dvec2(0)) const;
  glm::dvec3 AsVec3(glm::dvec3 fallback = glm::dvec3(0)) const;
  glm::dvec4 AsVec4(glm::dvec4 fallback = glm::dvec4(0)) const;
  // matrix4d as authored (row-major, row vectors) converted to glm's column-vector form.
  glm::dmat4 AsMatrix4(glm::dmat4 fallback = glm::dmat4(1.0)) const;
  // quat as authored "(real, i, j, k)".
  glm::dquat AsQuat(glm::dquat fallback = glm::dquat(1, 0, 0, 0)) const;

  std::vector<float> AsFloatArray() const;
  std::vector<int> AsIntArray() const;
  std::vector<glm::vec2> AsVec2Array() const;
  std::vector<glm::vec3> AsVec3Array() const;
  std::vector<glm::vec4> AsVec4Array() const;
  std::vector<std::string> AsStringArray() const;

  // Linear interpolation of numeric values of the same shape (quaternions slerp);
  // anything else holds `a` (USD's held interpolation for non-numeric types).
  static Value Lerp(const Value& a, const Value& b, double t);

  bool operator==(const Value& o) const;
  bool operator!=(const Value& o) const { return !(*this == o); }

 private:
  Kind kind_ = Kind::Empty;
  std::string typeName_;
  bool isArray_ = false;
  std::vector<double> numbers_;
  std::shared_ptr<const DeferredNumbers> deferred_;  // instead of numbers_, when set
  std::vector<std::string> strings_;
  std::shared_ptr<const hds::Dictionary> dict_;
};

// Time samples of one attribute, ordered by time code.
using TimeSamples = std::map<double, Value>;

}  // namespace hds
