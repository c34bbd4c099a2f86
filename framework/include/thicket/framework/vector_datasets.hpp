#pragma once
#include <span>
#include <string_view>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/sink.hpp"

namespace thicket {

// Writes N vectors as an N x 3 float64 dataset (the layout Hdf5Input::read_vectors reads).
void write_vectors(Sink& sink, std::string_view dataset, std::span<const Vec3> vectors);

}  // namespace thicket
