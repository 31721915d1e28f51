#pragma once
// Which bodies a view draws (the background is always drawn); parts can be left out for plain
// pictures and tests.
namespace chutesim::render {

struct SceneParts {
  bool capsule = true;
  bool canopies = true;  // domes, suspension lines and bags
  bool risers = true;
};

}  // namespace chutesim::render
