// The lancer version string, set by CMake from project(VERSION).
#pragma once

namespace lancer {

const char* version_string();

}  // namespace lancer
