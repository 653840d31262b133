// Placeholder until the BVH reader and writer lands.
#include <stdexcept>

#include "io/bvh.hpp"

namespace mocapkf::io {
motion::Clip read_bvh(const std::filesystem::path&) { throw std::logic_error("BVH reader not implemented yet"); }
motion::Clip parse_bvh(std::string_view, std::string_view) { throw std::logic_error("BVH reader not implemented yet"); }
motion::Skeleton parse_bvh_header(std::string_view, std::string_view, int&, double&) { throw std::logic_error("BVH reader not implemented yet"); }
void write_bvh(const motion::Clip&, std::ostream&, const BvhWriteOptions&) { throw std::logic_error("BVH writer not implemented yet"); }
void write_bvh_file(const motion::Clip&, const std::filesystem::path&, const BvhWriteOptions&) { throw std::logic_error("BVH writer not implemented yet"); }
}  // namespace mocapkf::io
