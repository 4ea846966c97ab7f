#include "furrow/graph/node_type.h"

#include "furrow/graph/errors.h"
#include "furrow/graph/node.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace furrow::graph {
namespace {

bool isNumeric(ValueType t) {
  return t == ValueType::Int || t == ValueType::Double || t == ValueType::IntArray || t == ValueType::DoubleArray;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Applies `check` to every scalar the value holds (numbers and the coefficients of vectors,
// quaternions and matrices, element-wise for arrays).
template <class F>
void forEachScalar(const Value& value, F check) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Int> || std::is_same_v<T, double>) {
          check(static_cast<double>(v));
        } else if constexpr (std::is_same_v<T, Vec2> || std::is_same_v<T, Vec3> || std::is_same_v<T, Vec4> ||
                             std::is_same_v<T, Mat4>) {
          for (Eigen::Index i = 0; i < v.size(); ++i) check(v.data()[i]);
        } else if constexpr (std::is_same_v<T, Quat>) {
          for (int i = 0; i < 4; ++i) check(v.coeffs()[i]);
        } else if constexpr (std::is_same_v<T, std::vector<Int>> || std::is_same_v<T, std::vector<double>>) {
          for (auto e : v) check(static_cast<double>(e));
        } else if constexpr (std::is_same_v<T, std::vector<Vec2>> || std::is_same_v<T, std::vector<Vec3>> ||
                             std::is_same_v<T, std::vector<Mat4>>) {
          for (const auto& e : v)
            for (Eigen::Index i = 0; i < e.size(); ++i) check(e.data()[i]);
        } else if constexpr (std::is_same_v<T, std::vector<Quat>>) {
          for (const auto& e : v)
            for (int i = 0; i < 4; ++i) check(e.coeffs()[i]);
        }
      },
      value);
}

}  // namespace

Value validatePlugValue(const PlugSpec& spec, Value value, const std::string& where) {
  if (spec.type == ValueType::Double && valueHasType(value, ValueType::Int)) {
    value = static_cast<double>(std::get<Int>(value));
  }
  if (spec.type == ValueType::DoubleArray && valueHasType(value, ValueType::IntArray)) {
    const auto& ints = std::get<std::vector<Int>>(value);
    value = std::vector<double>(ints.begin(), ints.end());
  }
  if (!valueHasType(value, spec.type)) {
    throw GraphError(where + ": expects " + std::string(valueTypeName(spec.type)) +
                     (spec.objectType.empty() ? "" : " " + spec.objectType) + ", got " + describeValueType(value));
  }
  if (spec.type == ValueType::Object) {
    const auto& object = std::get<ObjectPtr>(value);
    if (object && !spec.objectType.empty() && object->typeName() != spec.objectType) {
      throw GraphError(where + ": expects a " + spec.objectType + " object, got " + std::string(object->typeName()));
    }
    return value;
  }
  forEachScalar(value, [&](double x) {
    if (!std::isfinite(x) && !spec.allowNonFinite) { throw GraphError(where + ": value " + formatNumber(x) + " is not finite"); }
    if (spec.minimum && x < *spec.minimum) {
      throw GraphError(where + ": value " + formatNumber(x) + " is below the minimum " + formatNumber(*spec.minimum));
    }
    if (spec.maximum && x > *spec.maximum) {
      throw GraphError(where + ": value " + formatNumber(x) + " is above the maximum " + formatNumber(*spec.maximum));
    }
  });
  if (!spec.choices.empty()) {
    const auto& s = std::get<std::string>(value);
    if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
      std::string allowed;
      for (const auto& c : spec.choices) allowed += (allowed.empty() ? "" : ", ") + c;
      throw GraphError(where + ": '" + s + "' is not one of: " + allowed);
    }
  }
  return value;
}

int NodeType::findPlug(std::string_view name) const {
  for (size_t i = 0; i < plugs_.size(); ++i) {
    if (plugs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Json NodeType::describe() const {
  Json plugs = Json::array();
  for (size_t i = 0; i < plugs_.size(); ++i) {
    const PlugSpec& p = plugs_[i];
    Json plug = {{"name", p.name},
                 {"direction", p.direction == Direction::In ? "in" : "out"},
                 {"type", valueTypeName(p.type)},
                 {"doc", p.doc}};
    if (!p.objectType.empty()) plug["objectType"] = p.objectType;
    if (p.direction == Direction::In) {
      if (p.type != ValueType::Object) plug["default"] = valueToJson(p.defaultValue);
      Json affects = Json::array();
      for (int out : affects_[i]) affects.push_back(plugs_[out].name);
      plug["affects"] = affects;
    }
    if (p.minimum) plug["minimum"] = *p.minimum;
    if (p.maximum) plug["maximum"] = *p.maximum;
    if (!p.choices.empty()) plug["choices"] = p.choices;
    if (p.isPath) plug["path"] = true;
    plugs.push_back(plug);
  }
  Json time = Json::array();
  for (int out : timeDependent_) time.push_back(plugs_[out].name);
  Json described = {{"name", name_}, {"version", version_}, {"doc", doc_}, {"plugs", plugs}, {"timeDependent", time}};
  if (!constant_.empty()) {
    Json constant = Json::array();
    for (int out : constant_) constant.push_back(plugs_[out].name);
    described["constant"] = constant;
  }
  return described;
}

NodeTypeBuilder::NodeTypeBuilder(std::string name, int version) {
  type_.name_ = std::move(name);
  type_.version_ = version;
}

PlugSpec& NodeTypeBuilder::PlugBuilder::spec() { return owner_.type_.plugs_[index_]; }
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::doc(std::string text) {
  spec().doc = std::move(text);
  return *this;
}
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::range(double lo, double hi) {
  spec().minimum = lo;
  spec().maximum = hi;
  return *this;
}
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::minimum(double v) {
  spec().minimum = v;
  return *this;
}
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::maximum(double v) {
  spec().maximum = v;
  return *this;
}
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::choices(std::vector<std::string> c) {
  spec().choices = std::move(c);
  return *this;
}
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::path() {
  spec().isPath = true;
  return *this;
}
NodeTypeBuilder::PlugBuilder& NodeTypeBuilder::PlugBuilder::allowNonFinite() {
  spec().allowNonFinite = true;
  return *this;
}

void NodeTypeBuilder::doc(std::string text) { type_.doc_ = std::move(text); }

NodeTypeBuilder::PlugBuilder NodeTypeBuilder::add(PlugSpec spec) {
  if (spec.name.empty() || type_.findPlug(spec.name) >= 0) {
    throw GraphError(where(spec.name) + ": plug name empty or declared twice");
  }
  type_.plugs_.push_back(std::move(spec));
  type_.affects_.emplace_back();
  return PlugBuilder(*this, type_.plugs_.size() - 1);
}

NodeTypeBuilder::PlugBuilder NodeTypeBuilder::input(std::string name, ValueType type, Value defaultValue) {
  PlugSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.defaultValue = std::move(defaultValue);
  return add(std::move(spec));
}

NodeTypeBuilder::PlugBuilder NodeTypeBuilder::objectInput(std::string name, std::string objectType) {
  PlugSpec spec;
  spec.name = std::move(name);
  spec.type = ValueType::Object;
  spec.objectType = std::move(objectType);
  spec.defaultValue = ObjectPtr();
  return add(std::move(spec));
}

NodeTypeBuilder::PlugBuilder NodeTypeBuilder::output(std::string name, ValueType type) {
  PlugSpec spec;
  spec.name = std::move(name);
  spec.direction = Direction::Out;
  spec.type = type;
  return add(std::move(spec));
}

NodeTypeBuilder::PlugBuilder NodeTypeBuilder::objectOutput(std::string name, std::string objectType) {
  PlugBuilder plug = output(std::move(name), ValueType::Object);
  type_.plugs_.back().objectType = std::move(objectType);
  return plug;
}

std::string NodeTypeBuilder::where(const std::string& plug) const {
  return "node type '" + type_.name_ + "' plug '" + plug + "'";
}

int NodeTypeBuilder::requirePlug(const std::string& name, Direction direction) const {
  const int index = type_.findPlug(name);
  if (index < 0 || type_.plugs_[index].direction != direction) {
    throw GraphError(where(name) + ": no such " + (direction == Direction::In ? "input" : "output"));
  }
  return index;
}

void NodeTypeBuilder::affects(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  for (const auto& in : inputs) {
    const int i = requirePlug(in, Direction::In);
    for (const auto& out : outputs) {
      const int o = requirePlug(out, Direction::Out);
      auto& list = type_.affects_[i];
      if (std::find(list.begin(), list.end(), o) == list.end()) list.push_back(o);
    }
  }
}

void NodeTypeBuilder::timeDependent(const std::vector<std::string>& outputs) {
  for (const auto& out : outputs) type_.timeDependent_.push_back(requirePlug(out, Direction::Out));
}

void NodeTypeBuilder::constant(const std::vector<std::string>& outputs) {
  for (const auto& out : outputs) type_.constant_.push_back(requirePlug(out, Direction::Out));
}

void NodeTypeBuilder::migration(Migration migrate) { type_.migration_ = std::move(migrate); }

void NodeTypeBuilder::factory(std::function<std::unique_ptr<Node>()> make) { type_.factory_ = std::move(make); }

// Every output is affected by an input, time-dependent, or declared constant (and a constant one
// is neither of the others): a forgotten affects() would otherwise leave a cache never dirtied.
void NodeTypeBuilder::checkOutputDependencies() const {
  const auto contains = [](const std::vector<int>& sorted, int index) {
    return std::binary_search(sorted.begin(), sorted.end(), index);
  };
  for (size_t o = 0; o < type_.plugs_.size(); ++o) {
    if (type_.plugs_[o].direction != Direction::Out) continue;
    const int out = static_cast<int>(o);
    bool affected = false;
    for (const auto& list : type_.affects_) affected = affected || contains(list, out);
    const bool timed = contains(type_.timeDependent_, out);
    const std::string& name = type_.plugs_[o].name;
    if (contains(type_.constant_, out)) {
      if (affected || timed) {
        throw GraphError("node type '" + type_.name_ + "' output '" + name + "' is declared constant but " +
                         (affected ? "an input affects it" : "is also time-dependent"));
      }
    } else if (!affected && !timed) {
      throw GraphError("node type '" + type_.name_ + "' output '" + name +
                       "': no input affects it; declare it in affects(), timeDependent() or constant()");
    }
  }
}

std::shared_ptr<const NodeType> NodeTypeBuilder::build() {
  if (type_.name_.empty()) throw GraphError("node type without a name");
  if (type_.version_ < 1) throw GraphError("node type '" + type_.name_ + "': version must be >= 1");
  if (!type_.factory_) throw GraphError("node type '" + type_.name_ + "': no factory");
  for (auto& plug : type_.plugs_) {
    if (plug.direction == Direction::In && plug.type != ValueType::Object) {
      plug.defaultValue = validatePlugValue(plug, plug.defaultValue, where(plug.name) + " default");
    }
    if (!plug.choices.empty() && plug.type != ValueType::String) {
      throw GraphError(where(plug.name) + ": choices need a string plug");
    }
    if (plug.minimum && !isNumeric(plug.type)) { throw GraphError(where(plug.name) + ": a range needs a numeric plug"); }
  }
  for (auto& list : type_.affects_) std::sort(list.begin(), list.end());
  std::sort(type_.timeDependent_.begin(), type_.timeDependent_.end());
  std::sort(type_.constant_.begin(), type_.constant_.end());
  checkOutputDependencies();
  return std::make_shared<const NodeType>(std::move(type_));
}

}  // namespace furrow::graph

namespace furrow::graph {
std::unique_ptr<Node> NodeType::create() const { return factory_(); }
}  // namespace furrow::graph
