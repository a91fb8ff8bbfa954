// The case-file spelling of each choice ("gidaspow-smooth", "vertical_velocity", ...). Internal to
// sim/case*; sim::name_of (sim/case.h) is the public view.
#pragma once

#include "sim/case.h"

#include <array>
#include <string_view>
#include <utility>
#include <vector>

namespace sim::casefile {

template <class E, std::size_t N>
using Names = std::array<std::pair<std::string_view, E>, N>;

constexpr Names<TracerLayout, 3> kTracerNames = {{{"lower_upper", TracerLayout::lower_upper},
                                                  {"left_right", TracerLayout::left_right},
                                                  {"none", TracerLayout::none}}};
constexpr Names<ContactModel, 2> kContactModelNames = {
    {{"linear", ContactModel::linear}, {"hertz", ContactModel::hertz}}};
constexpr Names<TangentialDamping, 2> kDampingNames = {
    {{"mindlin", TangentialDamping::mindlin}, {"normal", TangentialDamping::normal}}};
// "seed" is the paper preset's former name, still read (name_of gives the first spelling).
constexpr Names<Fidelity, 6> kFidelityNames = {{{"paper", Fidelity::paper},
                                                {"demo", Fidelity::demo},
                                                {"movie", Fidelity::movie},
                                                {"resolved", Fidelity::resolved},
                                                {"custom", Fidelity::custom},
                                                {"seed", Fidelity::paper}}};
constexpr Names<GasModel, 2> kGasModelNames = {
    {{"none", GasModel::none}, {"coupled", GasModel::coupled}}};
constexpr Names<DragModel, 3> kDragNames = {{{"seed", DragModel::seed},
                                             {"gidaspow", DragModel::gidaspow},
                                             {"gidaspow-smooth", DragModel::gidaspow_smooth}}};

constexpr Names<ColourMode, 3> kColourNames = {
    {{"group", ColourMode::group},
     {"speed", ColourMode::speed},
     {"vertical_velocity", ColourMode::vertical_velocity}}};
constexpr Names<ViewMode, 2> kViewNames = {{{"lab", ViewMode::lab}, {"column", ViewMode::column}}};
constexpr Names<RenderBackend, 2> kBackendNames = {
    {{"osmesa", RenderBackend::osmesa}, {"egl", RenderBackend::egl}}};
constexpr Names<VtkCompression, 3> kCompressionNames = {
    {{"zlib", VtkCompression::zlib}, {"lz4", VtkCompression::lz4}, {"none", VtkCompression::none}}};
constexpr Names<ParticleFormat, 2> kParticleFormatNames = {
    {{"vtu", ParticleFormat::vtu}, {"vtp", ParticleFormat::vtp}}};

template <class E, std::size_t N>
std::string_view name_of(const Names<E, N>& names, E value) {
  for (const auto& [name, candidate] : names) {
    if (candidate == value) return name;
  }
  return "?";
}

template <class E, std::size_t N>
std::vector<std::string_view> names_of(const Names<E, N>& names) {
  std::vector<std::string_view> out;
  for (const auto& entry : names) out.push_back(entry.first);
  return out;
}

}  // namespace sim::casefile
