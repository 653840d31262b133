#include "eval/keys.hpp"

#include <stdexcept>
#include <string>

namespace mocapkf::eval {

void check_keys(const std::vector<int>& keys, int frames) {
  const std::string where =
      " (clip of " + std::to_string(frames) + " frames, " + std::to_string(keys.size()) + " key frames)";
  if (frames < 1) throw std::invalid_argument("key frames: the clip has no frames" + where);
  if (keys.empty()) throw std::invalid_argument("key frames: the list is empty" + where);
  if (keys.front() != 0)
    throw std::invalid_argument("key frames: the first key is " + std::to_string(keys.front()) + ", must be 0" + where);
  if (keys.back() != frames - 1)
    throw std::invalid_argument("key frames: the last key is " + std::to_string(keys.back()) +
                                ", must be the last frame " + std::to_string(frames - 1) + where);
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i] <= keys[i - 1])
      throw std::invalid_argument("key frames: keys[" + std::to_string(i) + "] = " + std::to_string(keys[i]) +
                                  " does not follow keys[" + std::to_string(i - 1) +
                                  "] = " + std::to_string(keys[i - 1]) + " (must be sorted and unique)" + where);
}

}  // namespace mocapkf::eval
