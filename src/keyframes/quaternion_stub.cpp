// Placeholder until the 'quaternion' selector lands.
#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {
std::unique_ptr<Selector> make_quaternion_selector() { throw std::logic_error("the 'quaternion' selector is not implemented yet"); }
}  // namespace mocapkf::keyframes
