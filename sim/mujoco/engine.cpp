#include "sim/mujoco/engine.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <mutex>
#include <vector>
#include <stdexcept>

#include "sim/mujoco/engine_messages.hpp"

namespace stance::sim::mujoco {

namespace {

mjModel* compile(const std::string& mjcf) {
  install_engine_message_handlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "subject.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("3-D subject: MuJoCo's virtual file system refused the model");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteFileVFS(vfs.get(), name);
  if (m == nullptr) {
    throw std::invalid_argument(std::string("3-D subject: MuJoCo refused the generated model: ") +
                                error);
  }
  return m;
}

int root_body(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (id < 0) throw std::logic_error("3-D subject: the model has no pelvis");
  return id;
}

}  // namespace

// Copies live on several threads at once (perturbation_runner.cpp): the pool is locked.
struct Engine::SharedModel {
  explicit SharedModel(mjModel* m) : model(m) {}
  SharedModel(const SharedModel&) = delete;
  SharedModel& operator=(const SharedModel&) = delete;
  ~SharedModel() {
    for (mjData* d : retired) mj_deleteData(d);
    mj_deleteModel(model);
  }
  mjData* take() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!retired.empty()) {
        mjData* d = retired.back();
        retired.pop_back();
        return d;
      }
    }
    mjData* d = mj_makeData(model);
    if (d == nullptr) throw std::runtime_error("3-D subject: MuJoCo could not allocate its data");
    return d;
  }
  void give_back(mjData* d) {
    std::lock_guard<std::mutex> lock(mutex);
    retired.push_back(d);
  }

  mjModel* model;
  std::mutex mutex;
  std::vector<mjData*> retired;
};

Engine::Engine(const std::string& mjcf) : shared_model_(std::make_shared<SharedModel>(compile(mjcf))) {
  model = shared_model_->model;
  data = shared_model_->take();
  weld_wrench_ = std::make_unique<WeldWrench>(model, root_body(model));
}

Engine::Engine(const Engine& other)
    : model(other.model),
      shared_model_(other.shared_model_),
      weld_wrench_(std::make_unique<WeldWrench>(other.model, root_body(other.model))) {
  data = shared_model_->take();
  // mj_copyData overwrites the whole state (buffer and the stack in use), so a reused data
  // continues exactly as a fresh one would.
  mj_copyData(data, model, other.data);
}

void Engine::reserve_copies(int copies) {
  std::vector<mjData*> made;
  for (int k = 0; k < copies; ++k) made.push_back(shared_model_->take());
  for (mjData* d : made) shared_model_->give_back(d);
}

Engine::~Engine() { shared_model_->give_back(data); }

}  // namespace stance::sim::mujoco
