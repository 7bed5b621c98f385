#pragma once
// One MuJoCo model and its data, owned together. Copying an Engine shares the (immutable)
// model and deep-copies the data (mj_copyData): a copied subject continues from the same
// state, bit for bit, independently of the original. This is how a perturbation starts from
// a settled snapshot of the standing model instead of from a new settle (issue 13).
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

 private:
  std::shared_ptr<mjModel_> shared_model_;
  std::unique_ptr<WeldWrench> weld_wrench_;
};

}  // namespace stance::sim::mujoco
