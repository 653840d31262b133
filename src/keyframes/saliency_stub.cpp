// Placeholder until the 'saliency' selector lands.
#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {
std::unique_ptr<Selector> make_saliency_selector() { throw std::logic_error("the 'saliency' selector is not implemented yet"); }
}  // namespace mocapkf::keyframes
