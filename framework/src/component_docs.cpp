#include "thicket/framework/component_docs.hpp"

#include <algorithm>
#include <cstddef>

#include "schema_text.hpp"
#include "thicket/framework/scene.hpp"

namespace thicket {
namespace {

// `forces` and `observers` get their own chapters; the top-level listing does not expand them.
bool has_own_chapter(const std::string& top_level_key) { return top_level_key == "forces" || top_level_key == "observers"; }

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : separator) + word;
  return text;
}

std::string describe_items(const ParameterSpec& spec) {
  if (spec.max_items && *spec.max_items == spec.min_items) return std::to_string(spec.min_items) + " items";
  if (spec.max_items && spec.min_items > 0) {
    return std::to_string(spec.min_items) + " to " + std::to_string(*spec.max_items) + " items";
  }
  if (spec.max_items) return "at most " + std::to_string(*spec.max_items) + " items";
  if (spec.min_items > 0) return "at least " + std::to_string(spec.min_items) + (spec.min_items == 1 ? " item" : " items");
  return "";
}

// Bounds, allowed words and item counts, e.g. "> 0", "one of verlet, euler", "each >= 0; at least 1 item".
std::string allowed_values(const ParameterSpec& spec) {
  std::vector<std::string> parts;
  const std::string bounds = describe_bounds(spec.bounds);
  switch (spec.type) {
    case ParameterType::real:
    case ParameterType::integer:
      if (!bounds.empty()) parts.push_back(bounds);
      break;
    case ParameterType::real_or_auto:
      parts.push_back(bounds.empty() ? "a real or auto" : bounds + " or auto");
      break;
    case ParameterType::vector3:
      parts.push_back(bounds.empty() ? "[x, y, z]" : "[x, y, z], each " + bounds);
      break;
    case ParameterType::real_list:
      if (!bounds.empty()) parts.push_back("each " + bounds);
      break;
    case ParameterType::choice:
      parts.push_back("one of " + join(spec.choices, ", "));
      break;
    case ParameterType::section_list:
      if (!spec.variant_key.empty()) parts.push_back(spec.variant_key + ": " + join(spec.variants, ", "));
      break;
    case ParameterType::boolean:
    case ParameterType::text:
    case ParameterType::path:
    case ParameterType::path_list:
    case ParameterType::section:
      break;
  }
  const bool is_list = spec.type == ParameterType::real_list || spec.type == ParameterType::path_list ||
                       spec.type == ParameterType::section_list;
  if (is_list && !describe_items(spec).empty()) parts.push_back(describe_items(spec));
  return join(parts, "; ");
}

std::string group_sentences(const ParameterSchema& schema, bool markdown) {
  const auto keys = [&](const std::vector<std::string>& group) {
    std::vector<std::string> names;
    for (const std::string& key : group) names.push_back(markdown ? "`" + key + "`" : key);
    return join(names, ", ");
  };
  std::string text;
  for (const auto& group : schema.exactly_one_groups()) text += "exactly one of: " + keys(group) + "\n";
  for (const auto& group : schema.at_most_one_groups()) text += "at most one of: " + keys(group) + "\n";
  return text;
}

bool expands(const ParameterSpec& spec) {
  return spec.section && (spec.type == ParameterType::section ||
                          (spec.type == ParameterType::section_list && spec.variant_key.empty()));
}

// ---- plain text ---------------------------------------------------------------------------

std::string spaces(std::size_t count) { return std::string(count, ' '); }

void list_schema(std::string& out, const ParameterSchema& schema, std::size_t indent, bool top_level) {
  std::string groups = group_sentences(schema, false);
  for (std::size_t at = 0; at < groups.size();) {
    const std::size_t end = groups.find('\n', at);
    out += spaces(indent) + "(" + groups.substr(at, end - at) + ")\n";
    at = end + 1;
  }
  for (const ParameterSpec& spec : schema.parameters()) {
    std::string line = spaces(indent) + spec.name + ": " + to_string(spec.type);
    const std::string allowed = allowed_values(spec);
    if (!allowed.empty()) line += ", " + allowed;
    if (spec.required) line += ", required";
    else if (!spec.default_value.empty()) line += ", default " + spec.default_value;
    else line += ", optional";
    out += line + "\n";
    if (!spec.doc.empty()) out += spaces(indent + 4) + spec.doc + "\n";
    if (expands(spec) && !(top_level && has_own_chapter(spec.name))) list_schema(out, *spec.section, indent + 2, false);
  }
}

// ---- Markdown -----------------------------------------------------------------------------

std::string cell(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += "\\|";
    else if (c == '<') escaped += "&lt;";  // `<name>` would otherwise be read as an HTML tag
    else if (c == '\n') escaped += ' ';
    else escaped += c;
  }
  return escaped;
}

std::string code(const std::string& text) { return "`" + text + "`"; }

std::string heading(std::size_t level, const std::string& title) {
  return std::string(std::min<std::size_t>(level, 6), '#') + " " + title + "\n\n";
}

void table_of(std::string& out, const ParameterSchema& schema, const std::string& path, std::size_t level,
              bool top_level) {
  const std::string groups = group_sentences(schema, true);
  for (std::size_t at = 0; at < groups.size();) {
    const std::size_t end = groups.find('\n', at);
    std::string sentence = groups.substr(at, end - at);
    sentence[0] = static_cast<char>(sentence[0] - 'a' + 'A');
    out += sentence + ".\n\n";
    at = end + 1;
  }
  if (schema.parameters().empty()) {
    out += "No parameters.\n\n";
    return;
  }
  out += "| Key | Type | Default | Allowed values | Description |\n";
  out += "|---|---|---|---|---|\n";
  for (const ParameterSpec& spec : schema.parameters()) {
    const std::string default_text =
        spec.required ? "**required**" : spec.default_value.empty() ? "-" : code(spec.default_value);
    const std::string allowed = allowed_values(spec);
    out += "| " + code(spec.name) + " | " + to_string(spec.type) + " | " + cell(default_text) + " | " +
           (allowed.empty() ? "" : cell(allowed)) + " | " + cell(spec.doc) + " |\n";
  }
  out += "\n";
  for (const ParameterSpec& spec : schema.parameters()) {
    if (!expands(spec) || (top_level && has_own_chapter(spec.name))) continue;
    const std::string child = path.empty() ? spec.name : path + "." + spec.name;
    out += heading(level + 1, code(child));
    if (!spec.doc.empty()) out += cell(spec.doc) + "\n\n";
    table_of(out, *spec.section, child, level + 1, false);
  }
}

}  // namespace

std::string format_component_list(const Registry& registry) {
  std::string out;
  out += "SCENE KEYS (top level of the scene file)\n";
  list_schema(out, scene_schema(registry), 2, true);

  out += "\nFORCE TERMS (forces.<name>; a term not named in the scene is off)\n";
  if (registry.force_terms().empty()) out += "  (none registered)\n";
  for (const ComponentInfo& term : registry.force_terms()) {
    out += "  " + term.name + ": " + term.doc + "\n";
    list_schema(out, *term.schema, 4, false);
  }

  const std::shared_ptr<const ParameterSchema> trigger = Registry::trigger_schema();
  std::vector<std::string> trigger_keys;
  for (const ParameterSpec& spec : trigger->parameters()) trigger_keys.push_back(spec.name);
  out += "\nOBSERVERS (observers: - type: <name>)\n";
  if (registry.observers().empty()) out += "  (none registered)\n";
  for (const ComponentInfo& observer : registry.observers()) {
    out += "  " + observer.name + ": " + observer.doc + "\n";
    out += "    trigger keys: " + join(trigger_keys, ", ") + " (see TRIGGER KEYS)\n";
    list_schema(out, *observer.schema, 4, false);
  }

  out += "\nTRIGGER KEYS (accepted by every observer entry)\n";
  list_schema(out, *trigger, 2, false);
  return out;
}

std::string format_config_reference_markdown(const Registry& registry) {
  std::string out;
  out += heading(1, "Scene configuration reference");
  out += "Generated from the parameter declarations that validate scenes; do not edit by hand.\n"
         "A scene is a YAML map; any key can be overridden on the command line with\n"
         "`--set key.path=value` (the value is read as YAML).\n\n";

  out += heading(2, "Top-level keys");
  table_of(out, scene_schema(registry), "", 2, true);

  out += heading(2, "Force terms");
  out += "Each term is a section under `forces`; a term not named in the scene is off and costs nothing.\n\n";
  if (registry.force_terms().empty()) out += "None registered.\n\n";
  for (const ComponentInfo& term : registry.force_terms()) {
    out += heading(3, code("forces." + term.name));
    if (!term.doc.empty()) out += cell(term.doc) + "\n\n";
    table_of(out, *term.schema, "forces." + term.name, 3, false);
  }

  out += heading(2, "Observers");
  out += "Each entry of `observers` names its observer with `type` and also takes the\n"
         "[common observer keys](#common-observer-keys).\n\n";
  if (registry.observers().empty()) out += "None registered.\n\n";
  for (const ComponentInfo& observer : registry.observers()) {
    out += heading(3, code(observer.name));
    if (!observer.doc.empty()) out += cell(observer.doc) + "\n\n";
    table_of(out, *observer.schema, "observers[]", 3, false);
  }

  out += heading(2, "Common observer keys");
  table_of(out, *Registry::trigger_schema(), "observers[]", 2, false);
  // One newline at the end, as editors and `git diff` expect.
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

}  // namespace thicket
