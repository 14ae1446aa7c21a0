#pragma once
//! hvsph's version, kept in step with the project() call in CMakeLists.txt.
#define HVSPH_VERSION_MAJOR 0
#define HVSPH_VERSION_MINOR 1
#define HVSPH_VERSION_PATCH 0

namespace hvsph {
//! The library version as "major.minor.patch".
inline constexpr const char* version_string = "0.1.0";
}  // namespace hvsph
