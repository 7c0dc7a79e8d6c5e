#include "base/value.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/usda_types.h"

namespace hds {

namespace {

// Saturating double -> int: NaN and out-of-range values must not be UB.
int ToInt(double v, int fallback) {
  if (std::isnan(v)) return fallback;
  if (v >= double(std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  if (v <= double(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(v);
}

bool SameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Shortest-arc spherical interpolation of unit quaternions stored (real, i, j, k).
void SlerpInto(const double* a, const double* b, double t, double* out) {
  const glm::dquat qa(a[0], a[1], a[2], a[3]);
  glm::dquat qb(b[0], b[1], b[2], b[3]);
  if (glm::dot(qa, qb) < 0.0) qb = -qb;
  const glm::dquat q = glm::slerp(qa, qb, t);
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}

}  // namespace

Value Value::Blocked() {
  Value v;
  v.kind_ = Kind::Blocked;
  return v;
}

Value Value::Number(std::string typeName, double d) {
  Value v;
  v.kind_ = Kind::Number;
  v.typeName_ = std::move(typeName);
  v.numbers_.push_back(d);
  return v;
}

Value Value::Numbers(std::string typeName, std::vector<double> d, bool isArray) {
  Value v;
  v.kind_ = Kind::Number;
  v.typeName_ = std::move(typeName);
  v.numbers_ = std::move(d);
  v.isArray_ = isArray;
  return v;
}

const std::vector<double>& DeferredNumbers::Get() const {
  std::call_once(once_, [this] {
    decode_(numbers_);
    decoded_.store(true);
  });
  return numbers_;
}

Value Value::DeferredArray(std::string typeName, std::shared_ptr<const DeferredNumbers> numbers) {
  Value v;
  v.kind_ = Kind::Number;
  v.typeName_ = std::move(typeName);
  v.deferred_ = std::move(numbers);
  v.isArray_ = true;
  return v;
}

Value Value::Text(std::string typeName, std::string s) {
  Value v;
  v.kind_ = Kind::Text;
  v.typeName_ = std::move(typeName);
  v.strings_.push_back(std::move(s));
  return v;
}

Value Value::Texts(std::string typeName, std::vector<std::string> s, bool isArray) {
  Value v;
  v.kind_ = Kind::Text;
  v.typeName_ = std::move(typeName);
  v.strings_ = std::move(s);
  v.isArray_ = isArray;
  return v;
}

Value Value::Dict(hds::Dictionary d) {
  Value v;
  v.kind_ = Kind::Dictionary;
  v.typeName_ = "dictionary";
  v.dict_ = std::make_shared<const hds::Dictionary>(std::move(d));
  return v;
}

int Value::TupleSize() const {
  if (kind_ != Kind::Number) return 1;
  const int n = LookupUsdaType(typeName_).tupleSize;
  return n > 0 ? n : 1;
}

size_t Value::Count() const {
  switch (kind_) {
    case Kind::Empty:
    case Kind::Blocked:
      return 0;
    case Kind::Number:
      return isArray_ ? (deferred_ ? deferred_->size() : numbers_.size()) / size_t(TupleSize()) : 1;
    case Kind::Text:
      return isArray_ ? strings_.size() : 1;
    case Kind::Dictionary:
      return 1;
  }
  return 0;
}

const Dictionary& Value::dictionary() const {
  static const hds::Dictionary kEmpty;
  return dict_ ? *dict_ : kEmpty;
}

double Value::AsDouble(double fallback) const {
  return kind_ == Kind::Number && !numbers().empty() ? numbers()[0] : fallback;
}

int Value::AsInt(int fallback) const {
  return kind_ == Kind::Number && !numbers().empty() ? ToInt(numbers()[0], fallback) : fallback;
}

bool Value::AsBool(bool fallback) const {
  return kind_ == Kind::Number && !numbers().empty() ? numbers()[0] != 0.0 : fallback;
}

std::string Value::AsString(const std::string& fallback) const {
  return kind_ == Kind::Text && !strings_.empty() ? strings_[0] : fallback;
}

glm::dvec2 Value::AsVec2(glm::dvec2 fallback) const {
  if (kind_ != Kind::Number || numbers().size() < 2) return fallback;
  return {numbers()[0], numbers()[1]};
}

glm::dvec3 Value::AsVec3(glm::dvec3 fallback) const {
  if (kind_ != Kind::Number || numbers().size() < 3) return fallback;
  return {numbers()[0], numbers()[1], numbers()[2]};
}

glm::dvec4 Value::AsVec4(glm::dvec4 fallback) const {
  if (kind_ != Kind::Number || numbers().size() < 4) return fallback;
  return {numbers()[0], numbers()[1], numbers()[2], numbers()[3]};
}

glm::dmat4 Value::AsMatrix4(glm::dmat4 fallback) const {
  if (kind_ != Kind::Number || numbers().size() < 16) return fallback;
  // USD rows (row vectors, translation in row 3) are glm's columns (column vectors).
  glm::dmat4 m(1.0);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[row][col] = numbers()[size_t(row * 4 + col)];
  return m;
}

glm::dquat Value::AsQuat(glm::dquat fallback) const {
  if (kind_ != Kind::Number || numbers().size() < 4) return fallback;
  return glm::dquat(numbers()[0], numbers()[1], numbers()[2], numbers()[3]);
}

std::vector<float> Value::AsFloatArray() const {
  std::vector<float> out;
  if (kind_ != Kind::Number) return out;
  out.reserve(numbers().size());
  for (double d : numbers()) out.push_back(static_cast<float>(d));
  return out;
}

std::vector<int> Value::AsIntArray() const {
  std::vector<int> out;
  if (kind_ != Kind::Number) return out;
  out.reserve(numbers().size());
  for (double d : numbers()) out.push_back(ToInt(d, 0));
  return out;
}

std::vector<glm::vec2> Value::AsVec2Array() const {
  std::vector<glm::vec2> out;
  if (kind_ != Kind::Number || TupleSize() != 2) return out;
  out.reserve(numbers().size() / 2);
  for (size_t i = 0; i + 1 < numbers().size(); i += 2)
    out.emplace_back(float(numbers()[i]), float(numbers()[i + 1]));
  return out;
}

std::vector<glm::vec3> Value::AsVec3Array() const {
  std::vector<glm::vec3> out;
  if (kind_ != Kind::Number || TupleSize() != 3) return out;
  out.reserve(numbers().size() / 3);
  for (size_t i = 0; i + 2 < numbers().size(); i += 3)
    out.emplace_back(float(numbers()[i]), float(numbers()[i + 1]), float(numbers()[i + 2]));
  return out;
}

std::vector<glm::vec4> Value::AsVec4Array() const {
  std::vector<glm::vec4> out;
  if (kind_ != Kind::Number || TupleSize() != 4) return out;
  out.reserve(numbers().size() / 4);
  for (size_t i = 0; i + 3 < numbers().size(); i += 4)
    out.emplace_back(float(numbers()[i]), float(numbers()[i + 1]), float(numbers()[i + 2]),
                     float(numbers()[i + 3]));
  return out;
}

std::vector<std::string> Value::AsStringArray() const {
  return kind_ == Kind::Text ? strings_ : std::vector<std::string>{};
}

Value Value::Lerp(const Value& a, const Value& b, double t) {
  if (a.kind_ != Kind::Number || b.kind_ != Kind::Number || a.typeName_ != b.typeName_ ||
      a.isArray_ != b.isArray_ || a.Count() != b.Count())
    return a;
  const UsdaTypeInfo type = LookupUsdaType(a.typeName_);
  if (type.integral) return a;  // USD holds bool/int values between samples
  const std::vector<double>& na = a.numbers();
  const std::vector<double>& nb = b.numbers();
  Value out = Numbers(a.typeName_, na, a.isArray_);
  if (type.quaternion) {
    for (size_t i = 0; i + 3 < na.size(); i += 4) SlerpInto(&na[i], &nb[i], t, &out.numbers_[i]);
    return out;
  }
  for (size_t i = 0; i < na.size(); ++i) out.numbers_[i] = na[i] + (nb[i] - na[i]) * t;
  return out;
}

bool Value::operator==(const Value& o) const {
  if (kind_ != o.kind_ || typeName_ != o.typeName_ || isArray_ != o.isArray_) return false;
  const std::vector<double>& n = numbers();
  const std::vector<double>& on = o.numbers();
  if (n.size() != on.size() || strings_ != o.strings_) return false;
  for (size_t i = 0; i < n.size(); ++i)
    if (!SameNumber(n[i], on[i])) return false;
  if (kind_ == Kind::Dictionary) return dictionary() == o.dictionary();
  return true;
}

long Value::FirstNonFiniteElement() const {
  const size_t tuple = size_t(std::max(1, TupleSize()));
  for (size_t i = 0; i < numbers().size(); ++i)
    if (!std::isfinite(numbers()[i])) return long(i / tuple);
  return -1;
}

}  // namespace hds
