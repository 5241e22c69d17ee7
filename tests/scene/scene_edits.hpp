#pragma once
// The scene parser tests edit a good scene text and check what the parser says about the edit.
#include "scene/parse.hpp"

#include <catch2/catch.hpp>
#include <initializer_list>
#include <string>

namespace wetdem::test {

// `text` with its first `from` replaced by `to` (`from` must occur).
inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// An edit of a good scene and a part of the message the parser must reject it with.
struct Rejection {
  std::string from, to, message;
};

// Each edit of `good` (read as `file`) is rejected with an InputError whose message contains its part.
inline void check_rejections(const std::string& good, const std::string& file,
                             std::initializer_list<Rejection> rejections) {
  for (const Rejection& r : rejections) {
    INFO("edit: " << r.from << " -> " << r.to);
    CHECK_THROWS_WITH(scene::parse_scene(edited(good, r.from, r.to), file), Catch::Contains(r.message));
  }
}

} // namespace wetdem::test
