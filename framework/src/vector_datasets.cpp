#include "thicket/framework/vector_datasets.hpp"

#include <vector>

namespace thicket {

void write_vectors(Sink& sink, std::string_view dataset, std::span<const Vec3> vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  sink.write(dataset, flat, {vectors.size(), 3});
}

}  // namespace thicket
