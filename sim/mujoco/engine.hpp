#pragma once
// One MuJoCo model and its data, owned together. Copying an Engine shares the (immutable)
// model and deep-copies the data (mj_copyData): a copied subject continues from the same
// state, bit for bit, independently of the original. This is how a perturbation starts from
// a settled snapshot of the standing model instead of from a new settle (issue 13).
// A copy's data goes back to its model when the copy is destroyed and the next copy reuses
// it: mj_makeData into fresh memory took ~7.5 ms (page faults on its arena) against 0.03 ms
// reused, and the rise starts a settling copy every 0.5 s inside a 10 ms tick.
#include <memory>
#include <string>

#include "sim/mujoco/foot_wrench.hpp"

struct mjModel_;
struct mjData_;

namespace stance::sim::mujoco {

class Engine {
 public:
  // Compiles the MJCF. Throws std::invalid_argument with MuJoCo's message if it is refused.
  explicit Engine(const std::string& mjcf);
  Engine(const Engine& other);
  Engine& operator=(const Engine&) = delete;
  ~Engine();

  mjModel_* model = nullptr;  // shared between copies; never modified after compilation
  mjData_* data = nullptr;    // this copy's own state

  WeldWrench& weld_wrench() { return *weld_wrench_; }

  // Allocates the data of `copies` future copies now, outside any tick, for them to reuse.
  void reserve_copies(int copies);

  // The model and the data its retired copies leave behind (engine.cpp).
  struct SharedModel;

 private:
  std::shared_ptr<SharedModel> shared_model_;
  std::unique_ptr<WeldWrench> weld_wrench_;
};

}  // namespace stance::sim::mujoco
