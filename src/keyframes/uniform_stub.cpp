// Placeholder until the 'uniform' selector lands.
#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {
std::unique_ptr<Selector> make_uniform_selector() { throw std::logic_error("the 'uniform' selector is not implemented yet"); }
}  // namespace mocapkf::keyframes
