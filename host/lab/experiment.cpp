#include "host/lab/experiment.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "host/lab/gains.hpp"
#include "host/link/dsp_link.hpp"
#include "host/plant/plant.hpp"
#include "host/plant/sensor.hpp"
#include "host/sim/stepper.hpp"
#include "host/sim/trajectory.hpp"

namespace c30::lab {

namespace {

plant::SensorModel sensor_model(const ExperimentConfig& c) {
  plant::SensorModel s;
  s.pulses_per_rev = c.pulses_per_rev;
  s.quantisation = c.quantisation == "floor"     ? plant::Quantisation::kFloor
                   : c.quantisation == "nearest" ? plant::Quantisation::kNearest
                                                 : plant::Quantisation::kNone;
  for (int j = 0; j < 4; ++j) {
    s.position_noise[j] = c.position_noise[j];
    s.velocity_noise[j] = c.velocity_noise[j];
  }
  s.seed = c.seed;
  return s;
}

std::array<double, 4> arr(const plant::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

bool finite(const plant::PlantState& s) { return s.q.allFinite() && s.qd.allFinite() && s.i.allFinite(); }

}  // namespace

RunResult run_experiment(const ExperimentConfig& config, const std::string& controller,
                         link::ControllerLink& link, const Progress& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.controller = controller;
  result.link = link.name();

  // The true plant: the payload and the link uncertainty the controller is not told.
  const plant::ScaraModel model = plant::with_link_scale(plant::with_payload(plant::ScaraModel{}, config.payload),
                                                         config.link_scale);
  plant::DriveModel drive;
  drive.mode = config.drive == "voltage" ? plant::DriveMode::kVoltage : plant::DriveMode::kIdealCurrent;
  const plant::SensorModel sensor = sensor_model(config);
  plant::SensorData sensor_data(sensor);
  plant::ScaraData data;
  hostsim::StepperConfig stepper;
  stepper.sample_period = config.sample_period;
  stepper.substep = config.substep;
  const auto trajectory = *hostsim::trajectory_from_name(config.trajectory);

  link.configure(controller_parameters(config, controller));
  auto* dsp = dynamic_cast<link::DspLink*>(&link);
  if (dsp) result.cycles_per_sample = dsp->cycles_per_sample();

  plant::PlantState state;
  state.q = hostsim::reference(trajectory, 0.0).q;  // q(0) = q_r(0), at rest (controls.md §1.4)
  const uint32_t samples = sample_count(config);
  result.rows.reserve(samples);
  plant::Vector4d held = plant::Vector4d::Zero();  // the torque the amplifier holds
  plant::Vector4d previous_q = plant::Vector4d::Zero();
  bool have_previous = false;
  const uint32_t progress_step = std::max<uint32_t>(1, samples / 100);

  for (uint32_t k = 0; k < samples; ++k) {
    const double t = k * config.sample_period;
    SampleRow row;
    row.t = t;
    const plant::Measurement m = plant::measure(model, sensor, sensor_data, state.q, state.qd);
    plant::Vector4d qd_meas = m.qd;
    if (config.velocity == "backward_difference") {
      qd_meas = have_previous ? plant::Vector4d((m.q - previous_q) / config.sample_period) : plant::Vector4d::Zero();
      previous_q = m.q;
      have_previous = true;
    }
    const hostsim::ReferencePoint r = hostsim::reference(trajectory, t);

    link::SampleInput input;
    input.index = k;
    for (int j = 0; j < 4; ++j) {
      double* b = &input.joints[static_cast<size_t>(SCARA_SAMPLE_STRIDE * j)];
      b[SCARA_SAMPLE_Q] = m.q[j];
      b[SCARA_SAMPLE_QD] = qd_meas[j];
      b[SCARA_SAMPLE_QR] = r.q[j];
      b[SCARA_SAMPLE_QRD] = r.qd[j];
      b[SCARA_SAMPLE_QRDD] = r.qdd[j];
    }
    link::SampleReply reply;
    try {
      reply = link.exchange(input);
    } catch (const link::DspStopped& e) {  // the samples so far are kept: the run ends here, reported
      result.dsp_stopped = e.what();
      result.incidents.push_back({t, k, e.cycle, e.what() + std::string(": run stopped")});
      break;
    }
    row.busy_cycles = reply.busy_cycles;
    row.reply_cycles = reply.replied ? reply.reply_cycle - reply.post_cycle : 0;
    row.overrun = reply.overrun;
    row.status = reply.status;
    row.missed = !reply.replied;
    if (reply.overrun) result.incidents.push_back({t, k, reply.post_cycle, "mailbox overrun: the sample was not accepted"});
    if (!reply.replied)
      result.incidents.push_back({t, k, reply.post_cycle + result.cycles_per_sample,
                                  "deadline miss: no torque reply before the next sample; the last torque is held"});
    for (const link::SampleReply::Late& l : reply.late) {
      // The sample it answers was a miss; its row now says when the doorbell really came.
      if (l.index < result.rows.size()) result.rows[l.index].reply_cycles = l.cycle - l.post;
      std::ostringstream s;
      s << "late reply: the torque for sample " << l.index << " came at cycle " << l.cycle << ", "
        << l.cycle - l.deadline << " cycles after its deadline (status 0x" << std::hex << l.status
        << "); not applied";
      result.incidents.push_back({t, k, l.cycle, s.str()});
    }
    for (const link::SampleReply::Unexpected& u : reply.unexpected) {
      ++result.unexpected_replies;
      result.incidents.push_back({t, k, u.cycle, "unexpected reply: " + u.what + "; not applied"});
    }
    for (const std::string& w : reply.bus_warnings) {
      ++result.bus_warnings;
      result.incidents.push_back({t, k, reply.post_cycle, "bus: " + w});
    }
    if (reply.replied && reply.status != 0) {
      std::ostringstream s;
      s << "the controller reported status 0x" << std::hex << reply.status;
      result.incidents.push_back({t, k, reply.reply_cycle, s.str()});
    }

    const plant::Vector4d fresh{reply.tau[0], reply.tau[1], reply.tau[2], reply.tau[3]};
    if (config.delay_samples == 0 && reply.replied) held = fresh;
    const plant::Vector4d applied = held;
    if (config.delay_samples == 1 && reply.replied) held = fresh;  // from the next sample on

    const plant::Vector4d command =
        drive.mode == plant::DriveMode::kVoltage ? plant::steady_state_voltage(model, applied, state.qd) : applied;
    row.q = arr(state.q);
    row.qd = arr(state.qd);
    row.qr = arr(r.q);
    row.qrd = arr(r.qd);
    row.qrdd = arr(r.qdd);
    row.e = arr(r.q - state.q);
    row.ed = arr(r.qd - state.qd);
    row.tau = arr(applied);
    row.q_meas = arr(m.q);
    row.qd_meas = arr(qd_meas);
    result.rows.push_back(row);

    hostsim::advance_sample(model, drive, data, state, command, stepper);
    if (!finite(state) || state.q.cwiseAbs().maxCoeff() > 1e3) {
      result.diverged = true;
      result.incidents.push_back({t + config.sample_period, k, reply.post_cycle + result.cycles_per_sample,
                                  "the plant diverged (non-finite or |q| > 1000): run stopped"});
      break;
    }
    if (progress && (k % progress_step == 0)) progress(static_cast<double>(k) / samples);
  }
  if (dsp) result.late_replies = dsp->late_replies();
  if (progress) progress(1.0);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace c30::lab
