// The character dressed like a person for pictures a pose estimator should take for one (the
// browser tests' fake webcam video, `kw render --performance`): skin, a shirt, trousers, shoes.
#pragma once

#include <mujoco/mujoco.h>

#include <array>

namespace kw {

// rgba of the performer's skin and clothes
struct PersonColours {
  std::array<float, 4> skin = {0.87f, 0.67f, 0.53f, 1.0f};      // head, forearms
  std::array<float, 4> shirt = {0.20f, 0.35f, 0.65f, 1.0f};     // chest, abdomen, upper arms
  std::array<float, 4> trousers = {0.18f, 0.18f, 0.22f, 1.0f};  // the rest of the legs
  std::array<float, 4> shoes = {0.08f, 0.08f, 0.08f, 1.0f};     // feet
};

// Recolours every geom of the character's bodies in `model` (a copy made for pictures: the
// colours change nothing in the physics); the floor keeps its checker.
void dress_as_person(mjModel* model, const PersonColours& colours = {});

}  // namespace kw
