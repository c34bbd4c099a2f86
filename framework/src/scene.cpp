#include "thicket/framework/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <variant>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "schema_text.hpp"
#include "thicket/framework/registry.hpp"

namespace thicket {
namespace {

constexpr const char* override_file = "--set";

// One step of a key path: a map key, or a list index (`observers[1]`).
using PathStep = std::variant<std::string, std::size_t>;

// "observers[1].every.strain" -> observers, 1, every, strain; nullopt when malformed.
std::optional<std::vector<PathStep>> split_key_path(const std::string& key_path) {
  std::vector<PathStep> steps;
  std::size_t at = 0;
  const auto is_name_char = [](char c) { return c != '.' && c != '[' && c != ']' && c != '=' && c != ' '; };
  while (true) {
    const std::size_t name_start = at;
    while (at < key_path.size() && is_name_char(key_path[at])) ++at;
    if (at == name_start) return std::nullopt;
    steps.emplace_back(key_path.substr(name_start, at - name_start));
    while (at < key_path.size() && key_path[at] == '[') {
      const std::size_t digits_start = ++at;
      while (at < key_path.size() && key_path[at] >= '0' && key_path[at] <= '9') ++at;
      if (at == digits_start || at >= key_path.size() || key_path[at] != ']') return std::nullopt;
      std::size_t index = 0;
      const auto [end, status] = std::from_chars(key_path.data() + digits_start, key_path.data() + at, index);
      if (status != std::errc() || end != key_path.data() + at) return std::nullopt;  // more digits than an index has
      steps.emplace_back(index);
      ++at;
    }
    if (at == key_path.size()) return steps;
    if (key_path[at] != '.') return std::nullopt;
    ++at;
  }
}

// The 1-based column in `key=value` where the value starts.
int value_column(const SceneOverride& override_) { return static_cast<int>(override_.key_path.size()) + 2; }

// The top-level key whose value holds a syntax error, for the key path of the message. The
// parser notices a missing `}` or `]` only where the next key starts, so an error at or before
// the colon of a top-level key belongs to the key above it.
std::string enclosing_top_level_key(const std::string& text, int error_line, int error_column) {
  std::istringstream lines(text);
  std::string line;
  std::string found = "(document)";
  for (int number = 0; std::getline(lines, line) && number <= error_line; ++number) {
    if (line.empty() || line[0] == ' ' || line[0] == '#' || line[0] == '-') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (number == error_line && error_column <= static_cast<int>(colon)) break;
    found = line.substr(0, colon);
  }
  return found;
}

// Where each document of a YAML text starts, and whether it is empty. yaml-cpp 0.7's LoadAll
// never returns on a ',' outside a flow collection (it yields empty documents
// without end: `thicket validate` on a file holding "," hung; found by fuzz/fuzz_scene_loader),
// so the documents are walked with a Parser, which stops where a document makes no progress.
class DocumentStarts : public YAML::EventHandler {
 public:
  struct Document {
    YAML::Mark start;
    bool empty = true;
  };

  static std::vector<Document> of(const std::string& text) {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    while (parser.HandleNextDocument(starts)) {
      const std::vector<Document>& found = starts.documents_;
      const bool stuck = found.size() > 1 && found.back().empty && found.back().start.pos == found[found.size() - 2].start.pos;
      if (stuck || found.size() > text.size() + 1) break;
    }
    return starts.documents_;
  }

  void OnDocumentStart(const YAML::Mark& mark) override {
    documents_.push_back({mark, true});
    first_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { first(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { first(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    first(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    first(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    first(mark, false);
  }
  void OnMapEnd() override {}

 private:
  void first(const YAML::Mark& mark, bool empty) {
    if (!first_) return;
    documents_.back() = {mark, empty};
    first_ = false;
  }

  std::vector<Document> documents_;
  bool first_ = false;
};

YAML::Node read_scene_document(const std::string& file) {
  const SourceLocation whole_file{file, 0, 0};
  std::error_code status;
  if (!std::filesystem::exists(file, status)) throw ConfigError(whole_file, "", "a scene file", "no such file");
  if (std::filesystem::is_directory(file, status)) throw ConfigError(whole_file, "", "a scene file", "a directory");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ConfigError(whole_file, "", "a readable scene file", "a file that cannot be read");

  std::vector<DocumentStarts::Document> documents;
  YAML::Node root;
  try {
    documents = DocumentStarts::of(text.str());
    root = YAML::Load(text.str());  // the first document
    // A scene is one document: keys in a second one (after `---`) would be ignored without a word.
    // An empty document after it (a trailing `---`) holds nothing to ignore.
    for (std::size_t k = 1; k < documents.size(); ++k) {
      if (documents[k].empty) continue;
      const YAML::Mark start = documents[k].start;
      const YAML::Node document = YAML::Load(text.str().substr(static_cast<std::size_t>(start.pos)));
      throw ConfigError({file, start.line + 1, start.column + 1}, "",
                        "one YAML document (the keys of a second, after '---', would be ignored)",
                        "document " + std::to_string(k + 1) + " (" + describe_found(document) + ")");
    }
  } catch (const YAML::Exception& error) {
    throw ConfigError({file, error.mark.line + 1, error.mark.column + 1},
                      enclosing_top_level_key(text.str(), error.mark.line, error.mark.column), "valid YAML",
                      error.msg);
  }
  if (!root.IsMap()) {
    const bool empty = !root.IsDefined() || root.IsNull();
    const SourceLocation where =
        root.Mark().is_null() ? SourceLocation{file, 1, 1} : SourceLocation{file, root.Mark().line + 1, root.Mark().column + 1};
    throw ConfigError(where, "", "a map of scene keys", empty ? "an empty document" : describe_found(root));
  }
  return root;
}

// Puts one override's value into the document, creating the maps on its way.
void apply_override(YAML::Node& root, const SceneOverride& override_) {
  const std::optional<std::vector<PathStep>> steps = split_key_path(override_.key_path);
  if (!steps) {
    throw ConfigError({override_file, 1, 1}, override_.key_path, "a key path like forces.contact.stiffness",
                      "'" + override_.key_path + "'");
  }
  YAML::Node value;
  try {
    value = YAML::Load(override_.value);
  } catch (const YAML::Exception& error) {
    throw ConfigError({override_file, error.mark.line + 1, value_column(override_) + error.mark.column},
                      override_.key_path, "valid YAML", error.msg);
  }

  // Rebind with reset(): assigning one yaml-cpp node to another would overwrite the tree.
  YAML::Node current;
  current.reset(root);
  std::string walked;
  for (std::size_t k = 0; k < steps->size(); ++k) {
    const bool last = k + 1 == steps->size();
    if (const auto* name = std::get_if<std::string>(&(*steps)[k])) {
      if (!current.IsMap() && !current.IsNull()) {
        throw ConfigError({override_file, 1, 1}, walked, "a map to set '" + *name + "' in", describe_found(current));
      }
      walked = walked.empty() ? *name : walked + "." + *name;
      if (last) {
        current[*name] = value;
      } else {
        if (!current[*name].IsDefined()) current[*name] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = current[*name];
        current.reset(next);
      }
    } else {
      const std::size_t index = std::get<std::size_t>((*steps)[k]);
      const std::string item = walked + "[" + std::to_string(index) + "]";
      if (!current.IsSequence() || index >= current.size()) {
        throw ConfigError({override_file, 1, 1}, item, "a list with an item [" + std::to_string(index) + "]",
                          describe_found(current));
      }
      walked = item;
      if (last) {
        current[index] = value;
      } else {
        YAML::Node next = current[index];
        current.reset(next);
      }
    }
  }
}

bool is_at_or_below(const std::string& path, const std::string& prefix) {
  return path == prefix || (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
                            (path[prefix.size()] == '.' || path[prefix.size()] == '['));
}

// The schema of the map at `steps` minus the last step, following sections and (by their
// variant key) list items; nullptr where the path leaves what the schema declares.
const ParameterSchema* schema_of_parent(const ParameterSchema& root_schema, const YAML::Node& root,
                                        const std::vector<PathStep>& steps) {
  const ParameterSchema* schema = &root_schema;
  const ParameterSpec* list = nullptr;  // the section_list an index step is into
  YAML::Node node;
  node.reset(root);
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    if (const auto* name = std::get_if<std::string>(&steps[k])) {
      if (schema == nullptr || !node.IsMap()) return nullptr;
      const ParameterSpec* spec = schema->find(*name);
      if (spec == nullptr) return nullptr;
      const YAML::Node& map = node;
      YAML::Node child = map[*name];
      node.reset(child);
      list = spec->type == ParameterType::section_list ? spec : nullptr;
      schema = spec->type == ParameterType::section ? spec->section.get() : nullptr;
    } else {
      if (list == nullptr || !node.IsSequence()) return nullptr;
      const YAML::Node& sequence = node;
      YAML::Node item = sequence[std::get<std::size_t>(steps[k])];
      node.reset(item);
      schema = list->section.get();
      if (!list->variant_key.empty()) {
        const YAML::Node& item_map = item;
        const YAML::Node kind = item.IsMap() ? item_map[list->variant_key] : YAML::Node();
        const bool known = kind.IsScalar() && list->variant_schema &&
                           std::find(list->variants.begin(), list->variants.end(), kind.Scalar()) != list->variants.end();
        schema = known ? list->variant_schema(kind.Scalar()).get() : nullptr;
      }
      list = nullptr;
    }
  }
  return schema;
}

// `--set run.strain=0.5` on a scene that says `run: {steps: 100}` means "run to strain 0.5":
// setting one key of an exactly-one / at-most-one group removes the other keys of the group
// that the file wrote (but not those another --set wrote: that conflict is reported).
void drop_replaced_alternatives(YAML::Node& root, const SceneOverride& override_, const ParameterSchema& schema,
                                const std::vector<OverrideOrigin>& origins) {
  const std::vector<PathStep> steps = *split_key_path(override_.key_path);
  const auto* key = std::get_if<std::string>(&steps.back());
  const ParameterSchema* parent_schema = schema_of_parent(schema, root, steps);
  if (key == nullptr || parent_schema == nullptr) return;
  const std::string parent_path = override_.key_path.substr(0, override_.key_path.size() - key->size());
  YAML::Node parent;
  parent.reset(root);
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    YAML::Node next = std::holds_alternative<std::string>(steps[k]) ? parent[std::get<std::string>(steps[k])]
                                                                     : parent[std::get<std::size_t>(steps[k])];
    parent.reset(next);
  }
  const auto drop_others = [&](const std::vector<std::vector<std::string>>& groups) {
    for (const std::vector<std::string>& group : groups) {
      if (std::find(group.begin(), group.end(), *key) == group.end()) continue;
      for (const std::string& other : group) {
        const std::string other_path = parent_path + other;
        const bool set_by_override = std::any_of(origins.begin(), origins.end(), [&](const OverrideOrigin& origin) {
          return is_at_or_below(origin.key_path, other_path);
        });
        if (other != *key && !set_by_override) parent.remove(other);
      }
    }
  };
  drop_others(parent_schema->exactly_one_groups());
  drop_others(parent_schema->at_most_one_groups());
}

// Applies the overrides in order and returns where their values came from; an origin that a
// later override replaced as a whole is dropped. With a schema, alternatives the file wrote
// to an overridden key are dropped too.
std::vector<OverrideOrigin> apply_overrides(YAML::Node& root, const std::vector<SceneOverride>& overrides,
                                            const ParameterSchema* schema) {
  std::vector<OverrideOrigin> origins;
  for (const SceneOverride& override_ : overrides) {
    apply_override(root, override_);
    if (schema != nullptr) drop_replaced_alternatives(root, override_, *schema, origins);
    std::erase_if(origins, [&](const OverrideOrigin& origin) { return is_at_or_below(origin.key_path, override_.key_path); });
    origins.push_back({override_.key_path, value_column(override_)});
  }
  return origins;
}

std::string scene_folder(const std::string& file) { return std::filesystem::path(file).parent_path().string(); }

ParameterSpec plugins_parameter() {
  return declare("plugins", ParameterType::path_list,
                 "shared objects with observer plugins, loaded before the observers are validated")
      .defaults_to("[]");
}

// A name is the output group /observers/<name>/ and the prefix of the summary's keys
// (<name>.eta_s): a '/' would make it a path in the HDF5 file and a '.' a key of another
// observer, so only letters, digits, '_' and '-' are taken.
bool is_observer_name(const std::string& name) {
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// Two observers writing to one output group would mix their data.
void check_observer_names(const Settings& scene) {
  std::map<std::string, std::size_t> seen;
  const std::vector<Settings>& observers = scene.sections("observers");
  for (std::size_t k = 0; k < observers.size(); ++k) {
    const Settings& entry = observers[k];
    if (!is_observer_name(entry.text("name"))) {
      entry.fail("name", "an observer name of letters, digits, '_' and '-' (it names the output group and the "
                         "summary keys)",
                 "'" + entry.text("name") + "'");
    }
    const std::string name = entry.text("name").empty() ? entry.text("type") : entry.text("name");
    const auto [first, inserted] = seen.emplace(name, k);
    if (!inserted) {
      entry.fail(entry.given("name") ? "name" : "type", "an observer name no other entry has (give each its own name:)",
                 "'" + name + "', as observers[" + std::to_string(first->second) + "]");
    }
  }
}

}  // namespace

SceneOverride parse_override(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos) {
    throw ConfigError({override_file, 1, 1}, "", "key.path=value", "'" + argument + "'");
  }
  SceneOverride parsed{argument.substr(0, equals), argument.substr(equals + 1)};
  if (!split_key_path(parsed.key_path)) {
    throw ConfigError({override_file, 1, 1}, parsed.key_path, "a key path like forces.contact.stiffness",
                      "'" + parsed.key_path + "'");
  }
  return parsed;
}

ParameterSchema scene_schema(const Registry& registry) {
  ParameterSchema schema("scene", "a thicket run: the system, its forces, how long to run and what to observe");
  schema.add(declare("seed", ParameterType::integer, "seed of every random choice (packing, ...); same seed, same result")
                 .defaults_to("1")
                 .at_least(0.0));

  auto run = std::make_shared<ParameterSchema>("run", "how long the run lasts");
  run->add(declare("strain", ParameterType::real, "run until the accumulated shear strain reaches this (strain units)")
               .greater_than(0.0));
  run->add(declare("steps", ParameterType::integer, "run this many time steps").at_least(1.0));
  run->exactly_one_of({"strain", "steps"});
  schema.add(declare("run", ParameterType::section, "how long the run lasts: strain | steps").of(run).is_required());

  for (const ParameterSpec& spec : registry.scene_parameters()) schema.add(spec);
  for (const ScenePreset& preset : registry.scene_presets()) schema.add(preset_parameter(preset));

  auto forces = std::make_shared<ParameterSchema>("forces", "the force terms; a term not named here is off");
  for (const ComponentInfo& term : registry.force_terms()) {
    forces->add(declare(term.name, ParameterType::section, term.doc).of(term.schema));
  }
  schema.add(declare("forces", ParameterType::section, "the force terms; a term not named here is off")
                 .of(forces)
                 .defaults_to("{}"));

  schema.add(plugins_parameter());

  std::map<std::string, std::shared_ptr<const ParameterSchema>> observer_schemas;
  ParameterSpec observers = declare("observers", ParameterType::section_list,
                                    "what to measure, and when; each entry names its observer by `type`")
                                .of(Registry::trigger_schema())
                                .defaults_to("[]");
  for (const ComponentInfo& observer : registry.observers()) {
    observers.variants.push_back(observer.name);
    observer_schemas.emplace(observer.name, registry.observer_schema(observer.name));
  }
  observers.variant_key = "type";
  observers.variant_schema = [observer_schemas](const std::string& type) -> std::shared_ptr<const ParameterSchema> {
    const auto found = observer_schemas.find(type);
    return found == observer_schemas.end() ? nullptr : found->second;
  };
  schema.add(observers);

  auto output = std::make_shared<ParameterSchema>("output", "where the results go");
  output->add(declare("file", ParameterType::text, "HDF5 output file; empty = <scene file stem>.h5 in the current directory")
                  .defaults_to("\"\""));
  output->add(declare("overwrite", ParameterType::boolean, "replace an existing output file instead of refusing to run")
                  .defaults_to("false"));
  schema.add(declare("output", ParameterType::section, "where the results go").of(output).defaults_to("{}"));
  return schema;
}

Scene load_scene(const std::string& file, const std::vector<SceneOverride>& overrides, const Registry& registry) {
  YAML::Node root = read_scene_document(file);
  const ParameterSchema schema = scene_schema(registry);
  std::vector<OverrideOrigin> origins = apply_overrides(root, overrides, &schema);
  // After the overrides: a preset fills only what neither the file nor --set wrote, and a
  // mistake in a filled value is reported where the preset is chosen.
  for (const PresetFill& fill : apply_scene_presets(root, registry.scene_presets())) {
    const bool chosen_by_override = std::any_of(origins.begin(), origins.end(), [&](const OverrideOrigin& origin) {
      return is_at_or_below(fill.preset_key, origin.key_path);
    });
    const YAML::Mark mark = static_cast<const YAML::Node&>(root)[fill.preset_key].Mark();
    const SourceLocation where = chosen_by_override || mark.is_null() ? SourceLocation{override_file, 1, 1}
                                                                      : SourceLocation{file, mark.line + 1, mark.column + 1};
    origins.push_back({fill.key_path, 1, where});
  }
  const SettingsBuilder builder(file, scene_folder(file), origins);
  Scene scene{file, builder.build(root, schema), ""};
  check_observer_names(scene.root);
  registry.check_scene(scene.root);
  YAML::Emitter emitter;
  emitter << scene.root.resolved();
  scene.resolved_yaml = std::string(emitter.c_str()) + "\n";
  return scene;
}

std::vector<ScenePlugin> scene_plugins(const std::string& file, const std::vector<SceneOverride>& overrides) {
  YAML::Node root = read_scene_document(file);
  const std::vector<OverrideOrigin> origins = apply_overrides(root, overrides, nullptr);
  // Only `plugins` is read now: the rest may name observers the plugins define.
  YAML::Node plugins_only(YAML::NodeType::Map);
  const YAML::Node& document = root;
  if (document["plugins"].IsDefined()) plugins_only["plugins"] = document["plugins"];
  ParameterSchema schema("scene", "");
  schema.add(plugins_parameter());
  const SettingsBuilder builder(file, scene_folder(file), origins);
  const Settings settings = builder.build(plugins_only, schema);
  const auto paths = settings.resolved()["plugins"].as<std::vector<std::string>>();
  std::vector<ScenePlugin> plugins;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string key = "plugins[" + std::to_string(k) + "]";
    plugins.push_back({paths[k], settings.location(key), key});
  }
  return plugins;
}

std::vector<std::string> scene_plugin_paths(const std::string& file, const std::vector<SceneOverride>& overrides) {
  std::vector<std::string> paths;
  for (const ScenePlugin& plugin : scene_plugins(file, overrides)) paths.push_back(plugin.path);
  return paths;
}

}  // namespace thicket
