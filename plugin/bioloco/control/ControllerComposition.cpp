#include "bioloco/control/ControllerComposition.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

#include "bioloco/io/NameList.h"
#include "bioloco/control/ArmSwing.h"
#include "bioloco/control/BodyPush.h"
#include "bioloco/control/ControllerSetup.h"
#include "bioloco/control/JointPdServo.h"
#include "bioloco/control/ReflexControllerComponent.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

namespace fs = std::filesystem;

namespace {

ControllerComponentFactory reflexFactory(const ReflexControllerParameters& p) {
  return [p](MusculoskeletalModel& model) -> std::unique_ptr<ControllerComponent> {
    return std::make_unique<ReflexControllerComponent>(model, p);
  };
}

struct Registry {
  std::mutex mutex;
  std::map<std::string, ControllerComponentParser> parsers;
  Registry() {
    parsers["reflex"] = [](const YamlNode& entry, const std::string& baseDir) {
      entry.expectKeys({"type", "file"});
      fs::path file = entry.getString("file");
      if (file.is_relative()) file = fs::path(baseDir) / file;
      const std::string path = file.lexically_normal().string();
      if (!fs::is_regular_file(path)) throw entry["file"].error("no such controller file: " + path);
      return reflexFactory(loadReflexControllerParameters(path));
    };
    parsers["push"] = [](const YamlNode& entry, const std::string&) {
      const BodyPushParameters p = parseBodyPushParameters(entry);
      return ControllerComponentFactory([p](MusculoskeletalModel& model) -> std::unique_ptr<ControllerComponent> {
        return std::make_unique<BodyPush>(model, p);
      });
    };
    parsers["arm_swing"] = [](const YamlNode& entry, const std::string&) {
      const ArmSwingParameters p = parseArmSwingParameters(entry);
      return ControllerComponentFactory([p](MusculoskeletalModel& model) -> std::unique_ptr<ControllerComponent> {
        return std::make_unique<ArmSwing>(model, p);
      });
    };
    parsers["joint_pd"] = [](const YamlNode& entry, const std::string&) {
      const JointPdServoParameters p = parseJointPdServoParameters(entry);
      const std::string where = entry.location();
      return ControllerComponentFactory([p, where](MusculoskeletalModel& model) -> std::unique_ptr<ControllerComponent> {
        return std::make_unique<JointPdServo>(model, p, where);
      });
    };
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void registerControllerComponentType(const std::string& type, ControllerComponentParser parser) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.parsers[type] = std::move(parser);
}

ControllerDescription reflexControllerDescription(const ReflexControllerParameters& parameters,
                                                  const GaitInitialState& initial_state) {
  ControllerDescription d;
  d.name = parameters.name;
  d.components.push_back(reflexFactory(parameters));
  d.initial_state = initial_state;
  return d;
}

namespace {

void visitEntries(const YamlNode& list, const std::string& baseDir, const ControllerComponentEntryVisitor& visit,
                  std::vector<std::string>& including);

/** `{type: include, file: F}`: the entries of composition file F (relative to `baseDir`), in its place. */
void visitInclude(const YamlNode& entry, const std::string& baseDir, const ControllerComponentEntryVisitor& visit,
                  std::vector<std::string>& including) {
  entry.expectKeys({"type", "file"});
  fs::path file = entry.getString("file");
  if (file.is_relative()) file = fs::path(baseDir) / file;
  const std::string path = file.lexically_normal().string();
  if (std::find(including.begin(), including.end(), path) != including.end())
    throw entry["file"].error("'" + path + "' includes itself");
  if (including.size() >= 8) throw entry["file"].error("includes nested deeper than 8 files");
  if (!fs::is_regular_file(path)) throw entry["file"].error("no such composition file: " + path);
  const YamlNode root = YamlNode::loadFile(path);
  root.expectFormat("bioloco-composition/1");
  root.expectKeys({"format", "components"}, {"name", "source", "provenance"});
  including.push_back(path);
  visitEntries(root["components"], file.parent_path().string(), visit, including);
  including.pop_back();
}

void visitEntries(const YamlNode& list, const std::string& baseDir, const ControllerComponentEntryVisitor& visit,
                  std::vector<std::string>& including) {
  if (!list.isSequence()) throw list.error("expected a list of components");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlNode entry = list[i];
    if (!entry.isMap() || !entry.has("type")) throw entry.error("a component needs a 'type:'");
    if (entry["type"].asString() == "include") visitInclude(entry, baseDir, visit, including);
    else visit(entry, baseDir);
  }
}

}  // namespace

void visitControllerComponentEntries(const YamlNode& list, const std::string& base_dir,
                                     const ControllerComponentEntryVisitor& visit) {
  std::vector<std::string> including;
  visitEntries(list, base_dir, visit, including);
}

ControllerComponentFactory parseControllerComponent(const YamlNode& entry, const std::string& baseDir) {
  if (!entry.isMap() || !entry.has("type")) throw entry.error("a component needs a 'type:'");
  const std::string type = entry["type"].asString();
  ControllerComponentParser parser;
  std::string known;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.parsers.find(type);
    if (it != r.parsers.end()) parser = it->second;
    known = joinNames(r.parsers, [](const auto& tp) { return tp.first; });
  }
  if (!parser) throw entry["type"].error("unknown component type '" + type + "'; known: include, " + known);
  return parser(entry, baseDir);
}

std::vector<ControllerComponentFactory> parseControllerComponents(const YamlNode& list, const std::string& baseDir) {
  std::vector<ControllerComponentFactory> out;
  visitControllerComponentEntries(list, baseDir, [&](const YamlNode& entry, const std::string& dir) {
    out.push_back(parseControllerComponent(entry, dir));
  });
  return out;
}

ControllerDescription loadControllerDescription(const std::string& path) {
  std::optional<ControllerSetup> unused;
  return loadControllerDescription(path, &unused);
}

ControllerDescription loadControllerDescription(const std::string& path, std::optional<ControllerSetup>* reflexSetup) {
  reflexSetup->reset();
  const YamlNode root = YamlNode::loadFile(path);
  if (!root.isMap()) throw root.error("expected a controller file (a map with a 'format:' key)");
  const std::string format = root.has("format") ? root["format"].asString() : "";
  if (format != "bioloco-composition/1") {  // a reflex controller file (its loader checks the format)
    const ControllerSetup setup = parseControllerSetup(root);
    ControllerDescription d = reflexControllerDescription(setup.parameters, setup.initial_state);
    d.file = path;
    *reflexSetup = setup;
    return d;
  }
  root.expectKeys({"format", "components"}, {"name", "source", "provenance", "initial_state"});
  ControllerDescription d;
  d.file = path;
  d.name = root.getString("name", fs::path(path).stem().string());
  d.initial_state = parseGaitInitialState(root);
  d.components = parseControllerComponents(root["components"], fs::path(path).parent_path().string());
  return d;
}

ControllerComposition::ControllerComposition(MusculoskeletalModel& model, const ControllerDescription& d)
    : model_(model) {
  std::vector<int> driver;  // channel → component index
  for (const auto& make : d.components) {
    model.updSystem().realizeTopology();  // components may read the model's default state while wiring
    components_.push_back(make(model));
    const ControllerComponent& c = *components_.back();
    for (int ch : c.drivenMuscleChannels()) {
      if (ch < 0) throw std::invalid_argument("ControllerComposition: negative excitation channel");
      if (static_cast<int>(driver.size()) <= ch) driver.resize(ch + 1, -1);
      if (driver[ch] >= 0)
        throw InputError((d.file.empty() ? std::string("controller") : d.file) + ": MTU '" +
                         model.getMuscles().at(ch).getParameters().name + "' is driven by two components ('" +
                         components_[driver[ch]]->name() + "' and '" + c.name() + "')");
      driver[ch] = static_cast<int>(components_.size()) - 1;
    }
    if (!phases_) phases_ = c.gaitPhases();
  }
  for (const auto& c : components_) c->bindGaitPhases(phases_);
  sourceOfChannel_.assign(driver.size(), nullptr);
  int drivers = 0;
  const ExcitationSource* single = nullptr;
  for (std::size_t ch = 0; ch < driver.size(); ++ch)
    if (driver[ch] >= 0) sourceOfChannel_[ch] = components_[driver[ch]]->excitationSource();
  for (const auto& c : components_)
    if (!c->drivenMuscleChannels().empty()) ++drivers, single = c->excitationSource();
  const bool drivesAll =
      std::count_if(driver.begin(), driver.end(), [](int k) { return k >= 0; }) ==
      static_cast<long>(model.getMuscles().size());
  model.updSystem().realizeTopology();
  // One component driving every MTU answers them directly (no extra indirection on the per-step path); its
  // channel numbering is the model's. Otherwise this composition routes each channel to its component.
  model.setExcitationSource(drivers == 1 && drivesAll ? single : this);
}

ControllerComposition::~ControllerComposition() { model_.setExcitationSource(nullptr); }

double ControllerComposition::maxStepSize() const {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& c : components_) h = std::min(h, c->maxStepSize());
  return h;
}

void ControllerComposition::initialize(SimTK::State& s) const {
  for (const auto& c : components_) c->initialize(s);
}

double ControllerComposition::jointTorqueSquared(const SimTK::State& s) const {
  double sum = 0;
  for (const auto& c : components_) sum += c->jointTorqueSquared(s);
  return sum;
}

double ControllerComposition::getExcitation(const SimTK::State& s, int channel) const {
  if (channel < 0 || channel >= static_cast<int>(sourceOfChannel_.size()) || !sourceOfChannel_[channel]) return 0.0;
  return sourceOfChannel_[channel]->getExcitation(s, channel);
}

}  // namespace bioloco
