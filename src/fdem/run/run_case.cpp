#include "fdem/run/run_case.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "fdem/core/error.hpp"
#include "fdem/core/execution_context.hpp"
#include "fdem/core/interrupt.hpp"
#include "fdem/core/mpi_world.hpp"
#include "fdem/io/atomic_file.hpp"
#include "fdem/io/checkpoint.hpp"
#include "fdem/io/folder_lock.hpp"
#include "fdem/io/input_file.hpp"
#include "fdem/io/progress.hpp"
#include "fdem/io/run_folder.hpp"
#include "fdem/model/mesh_builder.hpp"
#include "fdem/model/case_input.hpp"
#include "fdem/model/model_builder.hpp"
#include "fdem/model/validate.hpp"
#include "fdem/run/resource_limits.hpp"
#include "fdem/run/run_analysis.hpp"
#include "fdem/run/run_checkpoint.hpp"
#include "fdem/run/run_state.hpp"
#include "fdem/run/run_summary.hpp"

namespace fdem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void flush_all(RunState& r) {
  if (r.sensors) r.sensors->csv().flush();
  if (r.energy) r.energy->csv().flush();
  for (auto& m : r.monitors) m->csv().flush();
  for (auto& l : r.lines) l->csv().flush();
}

/// Sets the run up without writing anything: every check that can refuse
/// the case (mesh, limits, time step, boundaries, sensors, monitors,
/// sampling, output size) and, for a resume, the checkpoint loaded and the
/// files it needs checked. A case refused here leaves its folder as it was.
void prepare(const Case& c, const RunOptions& o, RunState& r) {
  std::optional<Checkpoint> resume;
  if (o.resume) resume = read_checkpoint(checkpoint_path(o.output_dir), r.fingerprint);
  validate(c);  // a Case built in code passes the checks of a case file
  check_planned_mesh(c);
  Mesh mesh = build_mesh(c);
  check_mesh_size(c, mesh);
  r.mesh = mesh_stats(mesh);
  r.meshed = true;
  r.sim = std::make_unique<Simulation>(build_simulation_parts(c, std::move(mesh)), *r.exec);
  Simulation& sim = *r.sim;
  check_output_size(c, sim);
  r.simd_variants = {sim.simd()};
  r.drive_tables = drive_table_digests(c);
  Probes probes = build_probes(c, sim, o.output_dir);
  r.sensors = std::move(probes.sensors);
  r.energy = std::move(probes.energy);
  r.monitors = std::move(probes.monitors);
  r.fields = std::move(probes.fields);
  r.lines = std::move(probes.lines);
  check_analysis(c, sim.dt(), !r.monitors.empty());
  for (const std::string& note : analysis_notes(c, sim.dt()))
    if ((!o.quiet || note.starts_with("warning")) && !(o.split_over_ranks && mpi_rank() > 0))
      std::fprintf(stderr, "fdem: %s\n", note.c_str());
  // The pre-stress last, after every quicker check: a resumed run has its
  // state, and the record, in the checkpoint.
  if (!resume) {
    if (sim.has_prestress()) r.prestress = run_prestress(sim);
    return;
  }
  r.earlier_s = load_checkpoint(checkpoint_path(o.output_dir), *resume, r);
  r.sensors->csv().check_resumable();
  r.energy->csv().check_resumable();
  for (auto& m : r.monitors) m->csv().check_resumable();
  for (auto& l : r.lines) l->csv().check_resumable();
  if (r.fields) r.fields->check_resumable();
}

/// Opens the output files: created for a fresh run, cut back to the
/// checkpoint's rows for a resumed one.
void open_outputs(const RunOptions& o, RunState& r) {
  const CsvOpen how = o.resume ? CsvOpen::resume : CsvOpen::create;
  r.sensors->csv().open(how);
  r.energy->csv().open(how);
  for (auto& m : r.monitors) m->csv().open(how);
  for (auto& l : r.lines) l->csv().open(how);
  if (r.fields) r.fields->open();
}

/// The signal that asked to stop: this process's, or under a domain split
/// any rank's (collective: every rank asks after every step, so that all stop
/// at the same step).
int stop_signal(const RunOptions& o) {
  return o.split_over_ranks ? max_over_ranks(interrupt_signal()) : interrupt_signal();
}

/// One step, and what to do after it: stop (a signal) or write a
/// checkpoint (`checkpoint_due`, rank 0's clock). Under a domain split every
/// rank's wish rides in the step's own exchange (Simulation::set_run_wish),
/// so that all stop, or gather the state for a checkpoint, after the same
/// step, without a message of their own: a signal that arrives during a
/// step takes effect after the next.
Simulation::RunWish step_once(const RunOptions& o, Simulation& sim, bool checkpoint_due) {
  if (!o.split_over_ranks) {
    sim.step();
    return {interrupt_signal(), checkpoint_due};
  }
  sim.set_run_wish({interrupt_signal(), checkpoint_due});
  sim.step();
  return sim.agreed_run_wish();
}

/// Writes the checkpoint of the run after the state is gathered from every
/// rank of a domain split (collective there; the others only gather).
void checkpoint(const std::string& dir, const Case& c, RunState& r, double wall_s) {
  r.sim->gather_state();
  save_checkpoint(dir, c, r, wall_s);
}

/// The exit status of an error (SPEC 3.1).
int status_of(const std::exception& e) {
  return dynamic_cast<const InputError*>(&e)         ? exit_bad_input
         : dynamic_cast<const InstabilityError*>(&e) ? exit_unstable
         : dynamic_cast<const OutputError*>(&e)      ? exit_io
                                                     : exit_internal;
}

/// After prepare() on every rank of a domain split: the worst status of the
/// ranks (collective), and from there on the split.
int agree_and_split(int status, const RunOptions& o, RunState& r) {
  const int worst = max_over_ranks(status);
  if (worst == exit_ok) {
    r.ranks = mpi_ranks();
    r.sim->enable_domain(mpi_rank(), mpi_ranks(), o.follow_rank_speeds);
    r.sim->emulate_slowdown(o.rank_slowdown);
  }
  return worst;
}

/// Ranks 1..R-1 of a domain split: the same setup as rank 0 (its observers
/// only name the nodes they watch: Simulation::enable_domain drops them),
/// then their share of every step, writing nothing, and their part of each
/// gather of the state for rank 0's checkpoints; rank 0 reports. Every error
/// of the run that the model makes (bad input, instability) is met on every
/// rank at once; any other error ends all ranks (abort_all_ranks), so none
/// waits.
int follow_run(const Case& c, const RunOptions& o, RunState& r) {
  int status = exit_ok;
  try {
    prepare(c, o, r);
  } catch (const std::exception& e) {
    status = status_of(e);
  }
  if (const int worst = agree_and_split(status, o, r); worst != exit_ok) return worst;
  if (stop_signal(o) != 0) return exit_interrupted;
  Simulation& sim = *r.sim;
  try {
    while (sim.step_index() < sim.total_steps()) {
      const Simulation::RunWish next = step_once(o, sim, false);
      if (next.signal != 0) break;
      if (next.checkpoint) sim.gather_state();
    }
    sim.gather_state();  // rank 0's last checkpoint
  } catch (const InstabilityError&) {
    return exit_unstable;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdem: rank %d: %s\n", mpi_rank(), e.what());
    abort_all_ranks(status_of(e));
  }
  return sim.step_index() < sim.total_steps() ? exit_interrupted : exit_ok;
}

/// Steps the prepared run to its end or to an interrupt, with checkpoints,
/// then analyses a complete run.
void simulate(const Case& c, const RunOptions& o, RunState& r) {
  Simulation& sim = *r.sim;
  const auto wall = [&] { return r.earlier_s + seconds_since(r.start); };
  write_summary(o.output_dir, c, r, false, "");
  Progress progress(sim.total_steps(), sim.dt(), !o.quiet, sim.step_index());
  const double every = c.output.checkpoint_every;
  auto last_checkpoint = Clock::now();
  try {
    while (sim.step_index() < sim.total_steps()) {
      const Simulation::RunWish next =
          step_once(o, sim, every > 0 && seconds_since(last_checkpoint) >= every);
      progress.update(sim.step_index());
      if (next.signal != 0) break;
      if (next.checkpoint) {
        checkpoint(o.output_dir, c, r, wall());
        last_checkpoint = Clock::now();
      }
    }
  } catch (...) {
    progress.finish();
    r.wall_s = wall();
    throw;
  }
  progress.finish();
  if (const ContactFields* contact = sim.contact(); contact && contact->capped_steps() > 0)
    std::fprintf(stderr,
                 "fdem: warning: on %zu steps some contact points were closed past their joint "
                 "law's cap (barton_bandis: 0.9 contact.max_closure; power_law: where the tangent "
                 "reaches contact.penalty / H_min), where the law continues along its tangent "
                 "(docs/case-file.md)\n",
                 contact->capped_steps());
  checkpoint(o.output_dir, c, r, wall());
  r.interrupted = sim.step_index() < sim.total_steps();
  if (!r.interrupted) {
    // Whole or not at all: summary.json reads r.analysis as complete.
    RunAnalysis analysis =
        analyse_run(c.analysis, *r.sensors, r.monitors, o.output_dir + "/spectrum.csv");
    analysis.lines = analyse_sensor_lines(c.analysis, r.lines);
    r.analysis = std::move(analysis);
  }
  r.wall_s = wall();
}

}  // namespace

Case read_resume_case(const std::string& output_dir, std::string* resolved) {
  // A run still writing the folder may not have its checkpoint yet: say so.
  check_folder_unlocked(output_dir);
  const std::string toml = output_dir + "/case.resolved.toml";
  *resolved = InputFile(toml, toml + ": cannot read it (--resume needs the output folder of a run): ",
                        kMaxTomlBytes)
                  .read();
  const std::string path = checkpoint_path(output_dir);
  const Checkpoint k = read_checkpoint(path, checkpoint_fingerprint(*resolved));
  BinaryReader in(k.payload, path);
  const std::string base_dir = in.get_string();
  Case c = parse_case(*resolved, toml, {}, nullptr);
  c.base_dir = base_dir;
  return c;
}

int run_case(const Case& c, const RunOptions& o) {
  const int threads = o.threads > 0 ? o.threads : default_thread_count();
  if (const int processors = processors_available(); o.threads > processors &&
                                           !(o.split_over_ranks && mpi_rank() > 0))
    std::fprintf(stderr,
                 "fdem: warning: --threads %d is more than the %d processors this process may "
                 "use; the threads of the step loop wait for each other by spinning, so the "
                 "extra ones slow the run down (4 threads on 2 processors: about twice the time "
                 "of 1)\n",
                 o.threads, processors);
  RunState r;
  r.exec = std::make_unique<ExecutionContext>(threads);
  r.fingerprint = checkpoint_fingerprint(o.resolved_toml);
  // Held to the end, past the error handling that may write summary.json.
  std::optional<FolderLock> lock;
  if (o.split_over_ranks && mpi_rank() > 0) return follow_run(c, o, r);
  try {
    try {
      check_folder_unlocked(o.output_dir);  // a second writer is refused at once
      prepare(c, o, r);
    } catch (const std::exception& e) {
      // Under a domain split the others wait in the agreement on the set-up.
      if (o.split_over_ranks) agree_and_split(status_of(e), o, r);
      throw;
    }
    if (o.split_over_ranks) {
      if (const int worst = agree_and_split(exit_ok, o, r); worst != exit_ok) {
        std::fprintf(stderr, "fdem: another rank could not set the run up (exit status %d)\n",
                     worst);
        return worst;
      }
    }
    if (const int signal = stop_signal(o); signal != 0) {
      // Asked to stop before the first step: nothing to save, and the
      // folder (an earlier run, or a checkpoint to resume) stays as it was.
      std::fprintf(stderr, "fdem: interrupted by %s before the run started; '%s' is unchanged\n",
                   signal == SIGINT ? "SIGINT" : "SIGTERM", o.output_dir.c_str());
      return exit_interrupted;
    }
    refuse_unsafe_outputs(o.output_dir);  // a refusal too leaves the folder as it was
    std::error_code ec;
    std::filesystem::create_directories(o.output_dir, ec);
    if (ec) throw OutputError("cannot create output folder '" + o.output_dir + "': " + ec.message());
    lock.emplace(o.output_dir);
    if (!o.resume) {
      remove_earlier_run(o.output_dir);
      write_file_atomic(o.output_dir + "/case.resolved.toml", o.resolved_toml);
    }
    open_outputs(o, r);
    r.outputs_started = true;
    simulate(c, o, r);
    write_summary(o.output_dir, c, r, !r.interrupted, "");
    if (!r.interrupted) return exit_ok;
    std::fprintf(stderr,
                 "fdem: interrupted by %s at step %zu of %zu: state saved in %s; continue "
                 "with: fdem run --resume %s\n",
                 interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM", r.sim->step_index(),
                 r.sim->total_steps(),
                 checkpoint_path(o.output_dir).c_str(), o.output_dir.c_str());
    return exit_interrupted;
  } catch (const std::exception& e) {
    const int status = status_of(e);
    const std::string message = status == exit_bad_input ? with_source(c.source, e.what()) : e.what();
    std::fprintf(stderr, "fdem: %s\n", message.c_str());
    // Flush what was recorded so the files end on whole rows, then mark
    // the summary incomplete (unless the case was refused before the run
    // touched its folder). Writing may itself fail (full disk): the first
    // error is the one reported.
    try {
      flush_all(r);
      if (r.outputs_started) write_summary(o.output_dir, c, r, false, message);
    } catch (const std::exception&) {
    }
    // Under a domain split the others would wait for this rank's next step,
    // unless they met the same error (bad input, instability: the same state).
    if (o.split_over_ranks && r.ranks > 1 && status != exit_unstable) abort_all_ranks(status);
    return status;
  }
}

}  // namespace fdem
