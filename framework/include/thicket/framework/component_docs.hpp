#pragma once
// The documentation of everything a scene can name, written from the same parameter
// declarations that validate scenes, so the two cannot drift apart.
#include <string>

#include "thicket/framework/registry.hpp"

namespace thicket {

// Plain text for `thicket list`: every top-level scene key, every force term, every observer
// and the keys common to all observers; each parameter with its type, default, bounds or
// allowed values, whether it is required, and its one-line doc.
[[nodiscard]] std::string format_component_list(const Registry& registry);

// The same as a Markdown document (docs/config-reference.md). Deterministic: the same
// registry gives the same bytes.
[[nodiscard]] std::string format_config_reference_markdown(const Registry& registry);

}  // namespace thicket
