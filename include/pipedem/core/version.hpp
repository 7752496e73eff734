#pragma once
/// \file
/// \brief Library version.
#define PIPEDEM_VERSION_MAJOR 0
#define PIPEDEM_VERSION_MINOR 1
#define PIPEDEM_VERSION_PATCH 0
namespace pipedem {
inline constexpr const char* version_string = "0.1.0";
}
