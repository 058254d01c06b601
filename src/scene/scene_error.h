#pragma once
// SceneError: a bad scene file or option, with its location already in the message
// ("scenes/x.toml:12:3: unknown key 'mas' in [[beanie]] 1 (did you mean 'm'?)").
#include <stdexcept>
#include <string>
#include <vector>

namespace ambient::scene {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The closest of `candidates` to `key` when it is a plausible typo, else "".
std::string suggestKey(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace ambient::scene
