#include "sim/fault_injection/faulty_sensors.hpp"

#include <array>

namespace stance::sim::faults {

namespace {

std::vector<ScheduledFault> of_devices(const std::vector<ScheduledFault>& faults,
                                       std::initializer_list<TargetDevice> devices) {
  std::vector<ScheduledFault> out;
  for (const ScheduledFault& f : faults) {
    for (TargetDevice d : devices) {
      if (f.spec.target.device == d) out.push_back(f);
    }
  }
  return out;
}

// Components [first, first + count), or just first + axis when the target names one.
std::vector<std::size_t> components(const Target& t, std::size_t first, std::size_t count) {
  if (t.axis) return {first + *t.axis};
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count; ++k) out.push_back(first + k);
  return out;
}

std::array<double, 6> to_array(const Wrench& w) { return {w.fx, w.fy, w.fz, w.mx, w.my, w.mz}; }
Wrench to_wrench(const std::array<double, 6>& a) { return {a[0], a[1], a[2], a[3], a[4], a[5]}; }

}  // namespace

// --- force plates -------------------------------------------------------------------------

FaultyForcePlates::Plate FaultyForcePlates::make_plate(TargetDevice device,
                                                       const std::vector<ScheduledFault>& faults) {
  const std::vector<ScheduledFault> mine = of_devices(faults, {device});
  std::vector<ValueFaults::Entry> entries;
  for (const ScheduledFault& f : value_faults_of(mine)) {
    entries.push_back({f, components(f.spec.target, 0, 6),
                       f.spec.magnitude.value_or(default_out_of_range(device))});
  }
  return Plate{SampleGate<PlateSample>(sample_faults_of(mine)), ValueFaults(std::move(entries))};
}

FaultyForcePlates::FaultyForcePlates(std::unique_ptr<drivers::ForcePlates> inner,
                                     const Subject& world, const std::vector<ScheduledFault>& faults)
    : Decorated(std::move(inner)),
      world_(world),
      left_(make_plate(TargetDevice::force_plate_left, faults)),
      right_(make_plate(TargetDevice::force_plate_right, faults)) {}

bool FaultyForcePlates::pass_plate(Plate& plate, Nanos now, const PlateSample& fresh) {
  std::optional<PlateSample> got = plate.gate.pass(now, fresh);
  if (!got) return false;
  std::array<double, 6> v = to_array(got->wrench);
  plate.values.apply(now, v);
  got->wrench = to_wrench(v);
  plate.delivered = *got;
  plate.have = true;
  return true;
}

drivers::IoResult FaultyForcePlates::do_read(ForcePlateSample& sample) {
  ForcePlateSample fresh;
  const drivers::IoResult r = inner_->read(fresh);
  if (r != drivers::IoResult::ok) return pass(r);
  const Nanos now = world_.now();
  const bool left = pass_plate(left_, now, fresh.left);
  const bool right = pass_plate(right_, now, fresh.right);
  if (!left && !right) return fail("no sample from either plate (injected fault)");
  if (left_.have) sample.left = left_.delivered;
  if (right_.have) sample.right = right_.delivered;
  return drivers::IoResult::ok;
}

// --- walker handles -----------------------------------------------------------------------

namespace {
std::vector<ValueFaults::Entry> walker_entries(const std::vector<ScheduledFault>& faults) {
  std::vector<ValueFaults::Entry> entries;
  for (const ScheduledFault& f : value_faults_of(faults)) {
    std::vector<std::size_t> comps;
    switch (f.spec.target.device) {
      case TargetDevice::walker_left: comps = components(f.spec.target, 0, 3); break;
      case TargetDevice::walker_right: comps = components(f.spec.target, 3, 3); break;
      default:  // both handles, the same axis on each
        comps = components(f.spec.target, 0, 3);
        for (std::size_t k = 0, n = comps.size(); k < n; ++k) comps.push_back(comps[k] + 3);
        break;
    }
    entries.push_back({f, comps, f.spec.magnitude.value_or(default_out_of_range(TargetDevice::walker))});
  }
  return entries;
}
}  // namespace

FaultyWalkerHandles::FaultyWalkerHandles(std::unique_ptr<drivers::WalkerHandles> inner,
                                         const Subject& world,
                                         const std::vector<ScheduledFault>& faults)
    : Decorated(std::move(inner)),
      world_(world),
      gate_(sample_faults_of(of_devices(faults, {TargetDevice::walker}))),
      values_(walker_entries(
          of_devices(faults, {TargetDevice::walker, TargetDevice::walker_left, TargetDevice::walker_right}))) {}

drivers::IoResult FaultyWalkerHandles::do_read(WalkerSample& sample) {
  WalkerSample fresh;
  const drivers::IoResult r = inner_->read(fresh);
  if (r != drivers::IoResult::ok) return pass(r);
  const Nanos now = world_.now();
  std::optional<WalkerSample> got = gate_.pass(now, fresh);
  if (!got) return fail("no sample (injected fault)");
  std::array<double, 6> v{got->left.x, got->left.y, got->left.z,
                          got->right.x, got->right.y, got->right.z};
  values_.apply(now, v);
  got->left = {v[0], v[1], v[2]};
  got->right = {v[3], v[4], v[5]};
  sample = *got;
  return drivers::IoResult::ok;
}

// --- joint sensors ------------------------------------------------------------------------

namespace {
std::vector<ValueFaults::Entry> joint_entries(const std::vector<ScheduledFault>& faults) {
  std::vector<ValueFaults::Entry> entries;
  for (const ScheduledFault& f : value_faults_of(faults)) {
    std::vector<std::size_t> comps = components(f.spec.target, 0, kJointCount);
    // A frozen or blank goniometer has no velocity either; offsets and noise are in rad.
    if (f.spec.mode == Mode::stuck || f.spec.mode == Mode::nan) {
      for (std::size_t k = 0, n = comps.size(); k < n; ++k) comps.push_back(comps[k] + kJointCount);
    }
    entries.push_back(
        {f, comps, f.spec.magnitude.value_or(default_out_of_range(TargetDevice::joint_sensors))});
  }
  return entries;
}
}  // namespace

FaultyJointSensors::FaultyJointSensors(std::unique_ptr<drivers::JointSensors> inner,
                                       const Subject& world,
                                       const std::vector<ScheduledFault>& faults)
    : Decorated(std::move(inner)),
      world_(world),
      gate_(sample_faults_of(of_devices(faults, {TargetDevice::joint_sensors}))),
      values_(joint_entries(of_devices(faults, {TargetDevice::joint_sensors}))) {}

drivers::IoResult FaultyJointSensors::do_read(JointSample& sample) {
  JointSample fresh;
  const drivers::IoResult r = inner_->read(fresh);
  if (r != drivers::IoResult::ok) return pass(r);
  const Nanos now = world_.now();
  std::optional<JointSample> got = gate_.pass(now, fresh);
  if (!got) return fail("no sample (injected fault)");
  std::array<double, 2 * kJointCount> v{};
  for (std::size_t k = 0; k < kJointCount; ++k) {
    v[k] = got->angle[k];
    v[k + kJointCount] = got->velocity[k];
  }
  values_.apply(now, v);
  for (std::size_t k = 0; k < kJointCount; ++k) {
    got->angle[k] = v[k];
    got->velocity[k] = v[k + kJointCount];
  }
  sample = *got;
  return drivers::IoResult::ok;
}

}  // namespace stance::sim::faults
