// USD values to Python and back: scalars as Python numbers and strings, tuples, matrices and
// numeric arrays as numpy arrays of the type's precision (float3[] -> float32 (N, 3)).
#include <pybind11/numpy.h>

#include <cstdint>

#include "base/usda_types.h"
#include "python/bindings.h"

namespace hds::python {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The numpy dtype of a numeric USD type: its precision (USD's float3 is 32-bit, point3d 64).
py::dtype DtypeOf(const std::string& t) {
  if (t == "bool") return py::dtype::of<bool>();
  if (t == "uchar") return py::dtype::of<uint8_t>();
  if (t == "int" || (t.rfind("int", 0) == 0 && t.size() == 4)) return py::dtype::of<int32_t>();
  if (t == "uint") return py::dtype::of<uint32_t>();
  if (t == "int64") return py::dtype::of<int64_t>();
  if (t == "uint64") return py::dtype::of<uint64_t>();
  if (t == "double" || t == "timecode" || t.rfind("double", 0) == 0 || EndsWith(t, "d"))
    return py::dtype::of<double>();
  if (t == "half" || t.rfind("half", 0) == 0 || EndsWith(t, "h")) return py::dtype("float16");
  return py::dtype::of<float>();
}

}  // namespace

py::object ToPython(const Value& v) {
  switch (v.kind()) {
    case Value::Kind::Empty:
    case Value::Kind::Blocked:
      return py::none();
    case Value::Kind::Dictionary: {
      py::dict d;
      for (const auto& [key, value] : v.dictionary()) d[py::str(key)] = ToPython(value);
      return std::move(d);
    }
    case Value::Kind::Text: {
      if (!v.isArray()) return py::str(v.AsString());
      py::list list;
      for (const std::string& s : v.strings()) list.append(py::str(s));
      return std::move(list);
    }
    case Value::Kind::Number:
      break;
  }
  const UsdaTypeInfo info = LookupUsdaType(v.typeName());
  const std::vector<double>& n = v.numbers();
  const int tuple = v.TupleSize();
  if (!v.isArray() && tuple == 1 && !n.empty()) {
    if (v.typeName() == "bool") return py::bool_(n[0] != 0.0);
    if (info.integral) return py::int_(int64_t(n[0]));
    return py::float_(n[0]);
  }
  std::vector<py::ssize_t> shape;
  if (v.isArray()) shape.push_back(py::ssize_t(tuple > 0 ? n.size() / size_t(tuple) : 0));
  if (info.matrixRows > 0) {
    shape.push_back(info.matrixRows);  // rows as authored (USD's row vectors)
    shape.push_back(info.matrixRows);
  } else if (tuple > 1) {
    shape.push_back(tuple);
  }
  // Converted by numpy from the doubles every number is held as (exact for each precision).
  py::array_t<double> doubles(shape);
  std::copy(n.begin(), n.begin() + std::min<size_t>(n.size(), size_t(doubles.size())),
            doubles.mutable_data());
  return doubles.attr("astype")(DtypeOf(v.typeName()));
}

bool FromPython(const py::handle& object, const std::string& typeName, Value* value,
                std::string* error) {
  const bool isArray = EndsWith(typeName, "[]");
  const std::string scalar = isArray ? typeName.substr(0, typeName.size() - 2) : typeName;
  const UsdaTypeInfo info = LookupUsdaType(scalar);
  try {
    if (info.valueClass == UsdaValueClass::Text) {
      if (!isArray) {
        *value = Value::Text(scalar, object.cast<std::string>());
      } else {
        *value = Value::Texts(scalar, object.cast<std::vector<std::string>>(), true);
      }
      return true;
    }
    if (info.valueClass != UsdaValueClass::Numeric) {
      *error = "values of type " + typeName + " cannot be set from Python";
      return false;
    }
    // Any nesting of numbers (a float, a tuple, a list of tuples, a numpy array) flattened.
    py::array_t<double, py::array::c_style | py::array::forcecast> a =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
    if (!a) {
      *error = "expected numbers for " + typeName + ", got " +
               std::string(py::str(py::type::handle_of(object).attr("__name__")));
      return false;
    }
    std::vector<double> numbers(a.data(), a.data() + a.size());
    const size_t tuple = size_t(info.tupleSize);
    if (!isArray && numbers.size() != tuple) {
      *error = typeName + " takes " + std::to_string(tuple) + " number(s), got " +
               std::to_string(numbers.size());
      return false;
    }
    if (isArray && numbers.size() % tuple != 0) {
      *error = typeName + " takes a multiple of " + std::to_string(tuple) + " numbers, got " +
               std::to_string(numbers.size());
      return false;
    }
    *value = isArray || tuple > 1 ? Value::Numbers(scalar, std::move(numbers), isArray)
                                  : Value::Number(scalar, numbers[0]);
    return true;
  } catch (const py::cast_error&) {
    *error =
        "expected " + std::string(isArray ? "a list of strings" : "a string") + " for " + typeName;
    return false;
  }
}

}  // namespace hds::python
