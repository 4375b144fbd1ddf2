#pragma once
// The element libraries of `tsesim compare` and `tsesim scaleup`: a path given on the command line, else the
// shipped configs/library/<machine>.json, which the SPH calibrator produces.
#include <filesystem>
#include <string>

namespace tsesim::oned {

// `given` when not empty (a path, or a name in configs/library); else the shipped library of `machine`. A
// missing shipped library is an InputError that says so and names `option` as the way to pass one.
std::filesystem::path library_or_shipped(const std::string& given, const std::string& machine, const std::string& option);

}  // namespace tsesim::oned
