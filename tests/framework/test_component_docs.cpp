#include "thicket/framework/component_docs.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "thicket/framework/scene.hpp"

namespace thicket {
namespace {

class IdleObserver : public Observer {
 public:
  [[nodiscard]] Needs needs() const override { return Need::positions; }
  void observe(const SnapshotView& snapshot, Sink& sink) override { (void)snapshot; (void)sink; }
};

ParameterSpec spec(std::string name, ParameterType type, std::string doc, std::string default_value = "") {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.doc = std::move(doc);
  s.default_value = std::move(default_value);
  return s;
}

// A registry made up for the test, with one parameter of each kind the docs must describe.
Registry docs_registry() {
  Registry registry;
  auto particles = std::make_shared<ParameterSchema>("particles", "the grains");
  ParameterSpec count = spec("count", ParameterType::integer, "how many grains");
  count.required = true;
  count.bounds.min = 1.0;
  particles->add(count);
  ParameterSpec fraction = spec("fraction", ParameterType::real, "volume fraction", "0.5");
  fraction.bounds = {0.0, 1.0, false, false};
  particles->add(fraction);
  ParameterSpec particles_spec = spec("particles", ParameterType::section, "the grains");
  particles_spec.section = particles;
  particles_spec.required = true;
  registry.add_scene_parameter(particles_spec);

  auto contact = std::make_shared<ParameterSchema>("contact", "linear springs");
  ParameterSpec stiffness = spec("stiffness", ParameterType::real, "spring constant k_n", "1e4");
  stiffness.bounds.min = 0.0;
  stiffness.bounds.min_inclusive = false;
  contact->add(stiffness);
  ParameterSpec model = spec("model", ParameterType::choice, "normal force law: hertz | hooke", "hooke");
  model.choices = {"hertz", "hooke"};
  contact->add(model);
  registry.add_force_term({"contact", "linear springs with Coulomb friction", contact});

  auto angles = std::make_shared<ParameterSchema>("angles", "contact angle distribution");
  angles->add(spec("bins", ParameterType::integer, "histogram bins", "36"));
  registry.add_observer({"angles", "P(theta) of contact normals", angles},
                        [](const Settings&) { return std::make_unique<IdleObserver>(); });
  return registry;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ComponentDocs, ListNamesEveryKeyWithItsTypeDefaultAndBounds) {
  const std::string list = format_component_list(docs_registry());
  EXPECT_TRUE(contains(list, "  seed: integer, >= 0, default 1\n")) << list;
  EXPECT_TRUE(contains(list, "      seed of every random choice (packing, ...); same seed, same result\n")) << list;
  EXPECT_TRUE(contains(list, "  run: section, required\n")) << list;
  EXPECT_TRUE(contains(list, "    (exactly one of: strain, steps)\n")) << list;
  EXPECT_TRUE(contains(list, "    strain: real, > 0, optional\n")) << list;
  EXPECT_TRUE(contains(list, "    count: integer, >= 1, required\n")) << list;
  EXPECT_TRUE(contains(list, "    fraction: real, in (0, 1), default 0.5\n")) << list;
  EXPECT_TRUE(contains(list, "  contact: linear springs with Coulomb friction\n")) << list;
  EXPECT_TRUE(contains(list, "    stiffness: real, > 0, default 1e4\n        spring constant k_n\n")) << list;
  EXPECT_TRUE(contains(list, "    model: choice, one of hertz, hooke, default hooke\n")) << list;
  EXPECT_TRUE(contains(list, "  angles: P(theta) of contact normals\n")) << list;
  EXPECT_TRUE(contains(list, "    trigger keys: type, name, every, at, after (see TRIGGER KEYS)\n")) << list;
  EXPECT_TRUE(contains(list, "    bins: integer, default 36\n")) << list;
  EXPECT_TRUE(contains(list, "    strains: real_list, each >= 0; at least 1 item, required\n")) << list;
  EXPECT_TRUE(contains(list, "  observers: section_list, type: angles, default []\n")) << list;
}

TEST(ComponentDocs, ListMentionsEveryDeclaredParameterOnce) {
  const Registry registry = docs_registry();
  const std::string list = format_component_list(registry);
  // Each force term's and observer's own parameter appears as a "name:" line.
  for (const char* line : {" stiffness: ", " model: ", " bins: ", " count: ", " fraction: ", " overwrite: ", " plugins: "}) {
    const std::size_t first = list.find(line);
    ASSERT_NE(first, std::string::npos) << line;
    EXPECT_EQ(list.find(line, first + 1), std::string::npos) << line << " listed twice";
  }
}

TEST(ComponentDocs, MarkdownHasATableRowPerParameter) {
  const std::string markdown = format_config_reference_markdown(docs_registry());
  EXPECT_EQ(markdown.rfind("# Scene configuration reference\n", 0), 0u);
  EXPECT_TRUE(contains(markdown, "| Key | Type | Default | Allowed values | Description |\n")) << markdown;
  EXPECT_TRUE(contains(markdown, "| `seed` | integer | `1` | >= 0 | seed of every random choice")) << markdown;
  EXPECT_TRUE(contains(markdown, "### `forces.contact`\n")) << markdown;
  EXPECT_TRUE(contains(markdown, "| `stiffness` | real | `1e4` | > 0 | spring constant k_n |\n")) << markdown;
  // A '|' in a doc would end the cell: it is escaped.
  EXPECT_TRUE(contains(markdown, "| normal force law: hertz \\| hooke |")) << markdown;
  EXPECT_TRUE(contains(markdown, "| `count` | integer | **required** | >= 1 | how many grains |")) << markdown;
  EXPECT_TRUE(contains(markdown, "### `angles`\n")) << markdown;
  EXPECT_TRUE(contains(markdown, "## Common observer keys\n")) << markdown;
  EXPECT_TRUE(contains(markdown, "### `observers[].every`\n")) << markdown;
  EXPECT_TRUE(contains(markdown, "output group /observers/&lt;name>/")) << markdown;  // not an HTML tag
  EXPECT_TRUE(contains(markdown, "Exactly one of: `every`, `at`.\n")) << markdown;
  EXPECT_EQ(markdown.back(), '\n');
  EXPECT_NE(markdown.substr(markdown.size() - 2), "\n\n");
}

TEST(ComponentDocs, OutputIsDeterministic) {
  EXPECT_EQ(format_config_reference_markdown(docs_registry()), format_config_reference_markdown(docs_registry()));
  EXPECT_EQ(format_component_list(docs_registry()), format_component_list(docs_registry()));
}

TEST(ComponentDocs, EmptyRegistryStillDocumentsTheFrameworkKeys) {
  const Registry registry;
  const std::string list = format_component_list(registry);
  EXPECT_TRUE(contains(list, "(none registered)")) << list;
  EXPECT_TRUE(contains(list, "  output: section, default {}\n")) << list;
  EXPECT_TRUE(contains(format_config_reference_markdown(registry), "None registered."));
}

}  // namespace
}  // namespace thicket
