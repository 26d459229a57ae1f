#pragma once
/// @file Text for XML and HTML documents the project writes (MuJoCo's MJCF, the viewer's page).

#include <string>
#include <string_view>

namespace stratagem {

/// `text` with &, <, > and " written as entities: safe as element text and inside a
/// double-quoted attribute.
std::string xmlEscaped(std::string_view text);

}  // namespace stratagem
