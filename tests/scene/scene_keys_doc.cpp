// Renders docs/scene-keys.md from the key declarations (scene/keys.hpp).
//   scene_keys_doc FILE          writes FILE
//   scene_keys_doc --check FILE  exit 1 (with a message) unless FILE holds exactly what would be written
#include "scene/keys.hpp"

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  const bool check = argc == 3 && std::string(argv[1]) == "--check";
  // A lone option (e.g. --help) is not a file name: writing the table into "./--help" happened once.
  if ((argc != 2 && !check) || (argc == 2 && argv[1][0] == '-')) {
    std::cerr << "usage: scene_keys_doc [--check] docs/scene-keys.md\n";
    return 2;
  }
  const std::string file = argv[argc - 1];
  const std::string md = wetdem::scene::scene_keys_markdown();
  if (check) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str() == md) return 0;
    std::cerr << file << " is out of date with model/scene/keys.hpp; regenerate it: scene_keys_doc " << file
              << "\n";
    return 1;
  }
  std::ofstream out(file, std::ios::binary);
  out << md;
  return out ? 0 : 1;
}
