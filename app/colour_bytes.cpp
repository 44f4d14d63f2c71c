#include "colour_bytes.hpp"

#include <algorithm>
#include <cmath>

namespace vfd::cli {

namespace {

/// One sample in [0, 1] of the given encoding -> an 8-bit sRGB value.
std::uint8_t vertexColourByte(float v, Encoding e) {
  double x = std::clamp(static_cast<double>(v), 0.0, 1.0);
  if (e == Encoding::Linear) x = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(x * 255));
}

}  // namespace

std::vector<Rgb8> vertexColourBytes(const std::vector<float>& values, int c, Encoding e) {
  std::vector<Rgb8> out(values.size() / c);
  for (size_t v = 0; v < out.size(); ++v)
    for (int k = 0; k < 3; ++k) out[v][k] = vertexColourByte(values[v * c + (c >= 3 ? k : 0)], e);
  return out;
}

std::vector<Vec3> vertexColoursOf(const std::vector<Rgb8>& bytes) {
  std::vector<Vec3> colours(bytes.size());
  for (size_t v = 0; v < colours.size(); ++v)
    colours[v] = Vec3(bytes[v][0], bytes[v][1], bytes[v][2]) / 255.0;
  return colours;
}

}  // namespace vfd::cli
