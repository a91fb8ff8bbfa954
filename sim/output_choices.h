// The choices of what a picture or a ParaView file shows and how it is written: case keys
// (output.*) that render/ and app/ use as they are (render/ maps them onto VTK and GL).
#pragma once

namespace sim {

enum class ColourMode { group, speed, vertical_velocity };  // what colours the particles
enum class ViewMode { lab, column };       // lab: drawn tilted, gravity down; column: upright
enum class RenderBackend { osmesa, egl };  // headless GL
enum class VtkCompression { none, zlib, lz4 };
enum class ParticleFormat { vtu, vtp };  // particle files: unstructured grid or poly data

}  // namespace sim
