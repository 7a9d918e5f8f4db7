//! What several commands share: the SMCTS knobs, aircraft options, start states, seeds,
//! thread counts and the wall clock injected into the core's searches.

use std::io::Write as _;

use clap::{Arg, ArgAction, ArgMatches, Args, Command};

use smcts_dogfight::aircraft::{AircraftParams, AircraftState};
use smcts_dogfight::search::Clock;
use smcts_dogfight::search::options::{OPTIONS, OptionKind, OptionSpec, default_of};
use smcts_dogfight::{Error, Tactic};

use crate::error::CliResult;

/// Wall time from `std::time::Instant`, injected into the core's searches.
pub struct WallClock(std::time::Instant);

impl WallClock {
    /// A clock starting now.
    pub fn new() -> Self {
        WallClock(std::time::Instant::now())
    }
}

impl Clock for WallClock {
    fn now_ms(&self) -> f64 {
        self.0.elapsed().as_secs_f64() * 1e3
    }
}

/// A fresh wall clock for one pilot.
pub fn clock() -> Box<dyn Clock + Send> {
    Box::new(WallClock::new())
}

/// Reads a seed in the core's one seed range, the browser's (clap shows this message
/// after the value), so that any run can be replayed on the page.
pub fn parse_seed(text: &str) -> Result<u64, String> {
    let range = smcts_dogfight::api::SEED;
    let refuse = || {
        format!(
            "a seed {} (exact as a JS number, so that the page can replay the run), e.g. 7",
            range.rule()
        )
    };
    let n = text.trim().parse::<u64>().map_err(|_| refuse())?;
    range.check_int("seed", n).map_err(|_| refuse())
}

/// Worker threads per core at most: more only add switching.
const THREADS_PER_CORE: usize = 4;

/// The thread count to use: all cores by default; at least 1; more than
/// [`THREADS_PER_CORE`] per core is capped there (with a note on stderr).
pub fn threads(requested: Option<usize>) -> CliResult<usize> {
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    match requested {
        None => Ok(cores),
        Some(0) => Err(Error::range("threads", 0.0, "must be an integer >= 1").into()),
        Some(t) if t > THREADS_PER_CORE * cores => {
            let cap = THREADS_PER_CORE * cores;
            let _ = writeln!(
                std::io::stderr(),
                "note: --threads {t} capped at {cap} ({THREADS_PER_CORE} per core on {cores} cores)"
            );
            Ok(cap)
        }
        Some(t) => Ok(t),
    }
}

/// SMCTS knobs shared by both players' search tactics (a tactic string such as
/// `smcts-m:policy=rm,iterations=5000` sets them per player and wins over these): one
/// flag per row of the core's option table (`--c`, `--ties`, `--secure-a`, ...), with
/// its help, choices and type read from the row.
#[derive(Debug, Clone, Default)]
pub struct SearchOpts {
    /// The flags given, as tactic options in the table's order (a policy before its
    /// parameters, a playout before its epsilon).
    given: Vec<(&'static str, String)>,
}

/// A tactic flag's help: `what`, then the core's tactic names.
pub fn tactic_help(what: &str) -> String {
    format!(
        "{what}: {} (with options: smcts-m:policy=rm,iterations=500)",
        Tactic::names().join(", ")
    )
}

/// A row's flag for clap.
fn flag(o: &'static OptionSpec) -> Arg {
    let mut help = o.help.to_string();
    let choices: Vec<&str> = (o.choices)().iter().map(|c| c.value).collect();
    if !choices.is_empty() {
        help = format!("{} ({}): {help}", o.label, choices.join(", "));
    } else {
        help = format!("{}: {help}", o.label);
    }
    if let Some(d) = default_of(o)
        && o.kind != OptionKind::Boolean
    {
        help = format!("{help} [preset: {}]", d.text());
    }
    let arg = Arg::new(o.flag).long(o.flag).help(help);
    match o.kind {
        OptionKind::Boolean => arg.action(ArgAction::SetTrue),
        OptionKind::Choice => arg.value_name("NAME"),
        OptionKind::Number => arg
            .value_parser(clap::value_parser!(f64))
            .allow_hyphen_values(true),
        OptionKind::Integer => arg.value_parser(clap::value_parser!(u64)),
    }
}

impl clap::Args for SearchOpts {
    fn augment_args(cmd: Command) -> Command {
        OPTIONS.iter().fold(cmd, |cmd, o| cmd.arg(flag(o)))
    }
    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl clap::FromArgMatches for SearchOpts {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut s = SearchOpts::default();
        s.update_from_arg_matches(m)?;
        Ok(s)
    }
    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        for o in &OPTIONS {
            let text = match o.kind {
                OptionKind::Boolean => m.get_flag(o.flag).then(|| "true".to_string()),
                OptionKind::Choice => m.get_one::<String>(o.flag).cloned(),
                OptionKind::Number => m.get_one::<f64>(o.flag).map(f64::to_string),
                OptionKind::Integer => m.get_one::<u64>(o.flag).map(u64::to_string),
            };
            if let Some(text) = text {
                self.given.retain(|(k, _)| *k != o.key);
                self.given.push((o.key, text));
            }
        }
        let order = |k: &str| OPTIONS.iter().position(|o| o.key == k);
        self.given.sort_by_key(|(k, _)| order(k));
        Ok(())
    }
}

impl SearchOpts {
    /// The knobs given, as tactic options in the order they must be applied.
    pub fn pairs(&self) -> Vec<(&'static str, String)> {
        self.given.clone()
    }

    /// Applies the shared knobs to a search tactic, then the tactic's own options.
    pub fn tactic(&self, field: &str, text: &str) -> Result<Tactic, Error> {
        let (name, own) = text.split_once(':').unwrap_or((text, ""));
        let t: Tactic = name.parse().map_err(|e: Error| e.within(field))?;
        // The shared knobs first, so that the tactic's own options win.
        self.apply(field, t)?
            .with_options(own)
            .map_err(|e| e.within(field))
    }

    /// Applies the shared knobs to `t` if it is a search tactic.
    pub fn apply(&self, field: &str, mut t: Tactic) -> Result<Tactic, Error> {
        if t.is_search() {
            for (k, v) in self.pairs() {
                t = t.with_option(k, &v).map_err(|e| e.within(field))?;
            }
        }
        Ok(t)
    }

    /// Refuses knobs that no player can use (neither tactic searches).
    pub fn check_used(&self, tactics: &[Tactic; 2]) -> Result<(), Error> {
        if !tactics.iter().any(Tactic::is_search) && !self.pairs().is_empty() {
            return Err(Error::Inconsistent {
                field: "search options".into(),
                rule: format!(
                    "apply to SMCTS tactics only ({}), and neither player uses one",
                    Tactic::search_names().join(", ")
                ),
            });
        }
        Ok(())
    }
}

/// Aircraft parameters; angles in degrees, the paper's Table 1 by default.
#[derive(Args, Debug, Clone)]
pub struct AircraftOpts {
    /// Airspeed, m/s.
    #[arg(long, default_value_t = 2.5, allow_hyphen_values = true)]
    pub speed: f64,
    /// Roll rate, deg/s.
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    pub roll_rate: f64,
    /// Bank limit, deg.
    #[arg(long, default_value_t = 23.0, allow_hyphen_values = true)]
    pub bank_max: f64,
    /// Integration time step, s.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    pub dt: f64,
    /// Substeps per maneuver.
    #[arg(long, default_value_t = 20)]
    pub substeps: u32,
}

impl AircraftOpts {
    /// The paper's aircraft.
    pub fn paper() -> Self {
        AircraftOpts {
            speed: 2.5,
            roll_rate: 45.0,
            bank_max: 23.0,
            dt: 0.05,
            substeps: 20,
        }
    }

    /// The parameters in SI units.
    pub fn params(&self) -> AircraftParams {
        AircraftParams {
            speed: self.speed,
            roll_rate: self.roll_rate.to_radians(),
            bank_max: self.bank_max.to_radians(),
            dt: self.dt,
            substeps: self.substeps,
        }
    }
}

/// A start `X,Y,HEADING_DEG,BANK_DEG` (m, m, deg clockwise from north, deg).
pub fn parse_init(
    field: &str,
    text: &str,
    params: &AircraftParams,
) -> Result<AircraftState, Error> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let expected = "four comma-separated numbers X,Y,HEADING_DEG,BANK_DEG, e.g. -3,2.5,-90,0";
    let bad = || Error::parse(field, text, expected);
    if parts.len() != 4 {
        return Err(bad());
    }
    let mut v = [0.0; 4];
    for (slot, part) in v.iter_mut().zip(&parts) {
        *slot = part.parse::<f64>().map_err(|_| bad())?;
    }
    let s = AircraftState::new(v[0], v[1], v[2].to_radians(), v[3].to_radians(), params);
    s.validate(params).map_err(|e| e.within(field))?;
    Ok(s)
}

/// The memory this process can be given now, MiB, and where that figure comes from.
#[derive(Clone, Debug, PartialEq)]
pub struct MachineMemory {
    /// MiB.
    pub mib: u64,
    /// Where it was read, for the error message.
    pub source: &'static str,
}

/// What dogfight assumes where it cannot read the machine's memory: what a wasm32
/// instance can have at most, so that no search accepted there outgrows a small machine.
const UNKNOWN_MEMORY_MIB: u64 = 4096;

/// The memory this process can be given now: on Linux the kernel's estimate of what
/// can be had without swapping (`MemAvailable`, or `MemTotal` on kernels without it),
/// lowered to what a cgroup limit leaves; on macOS the installed memory; elsewhere
/// [`UNKNOWN_MEMORY_MIB`].
pub fn machine_memory() -> MachineMemory {
    let mut best = os_memory();
    if let Some(mib) = cgroup_room_mib()
        && mib < best.mib
    {
        best = MachineMemory {
            mib,
            source: "the cgroup's memory limit less its usage",
        };
    }
    best
}

fn os_memory() -> MachineMemory {
    if let Ok(text) = std::fs::read_to_string("/proc/meminfo") {
        let field = |name: &str| {
            text.lines()
                .find_map(|l| l.strip_prefix(name))
                .and_then(|rest| rest.trim().strip_suffix("kB"))
                .and_then(|kb| kb.trim().parse::<u64>().ok())
                .map(|kb| kb / 1024)
        };
        if let Some(mib) = field("MemAvailable:") {
            return MachineMemory {
                mib,
                source: "MemAvailable in /proc/meminfo",
            };
        }
        if let Some(mib) = field("MemTotal:") {
            return MachineMemory {
                mib,
                source: "MemTotal in /proc/meminfo",
            };
        }
    }
    if cfg!(target_os = "macos")
        && let Ok(out) = std::process::Command::new("sysctl")
            .args(["-n", "hw.memsize"])
            .output()
        && let Ok(bytes) = String::from_utf8_lossy(&out.stdout).trim().parse::<u64>()
    {
        return MachineMemory {
            mib: bytes >> 20,
            source: "hw.memsize, the installed memory",
        };
    }
    MachineMemory {
        mib: UNKNOWN_MEMORY_MIB,
        source: "assumed: this system's memory could not be read",
    }
}

/// What a cgroup memory limit (v2 `memory.max`, v1 `memory.limit_in_bytes`) leaves
/// after its usage, MiB; none without a limit.
fn cgroup_room_mib() -> Option<u64> {
    let read =
        |path: &str| -> Option<u64> { std::fs::read_to_string(path).ok()?.trim().parse().ok() };
    let pairs = [
        ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"),
        (
            "/sys/fs/cgroup/memory/memory.limit_in_bytes",
            "/sys/fs/cgroup/memory/memory.usage_in_bytes",
        ),
    ];
    pairs.iter().find_map(|(limit, usage)| {
        // "max", or v1's near-2^63 for none, is no limit.
        let limit = read(limit).filter(|&l| l < 1 << 60)?;
        Some(limit.saturating_sub(read(usage).unwrap_or(0)) >> 20)
    })
}

/// The memory ceilings of a player's search trees: `(field, MiB)` of each searching
/// tactic, named `p1` or `p2`.
pub fn search_trees(tactics: &[Tactic; 2]) -> Vec<(&'static str, u32)> {
    ["p1", "p2"]
        .into_iter()
        .zip(tactics)
        .filter_map(|(field, t)| match t {
            Tactic::Smcts(c) => Some((field, c.memory_mb)),
            _ => None,
        })
        .collect()
}

/// Refuses memory ceilings that this machine cannot hold: `trees` are the `(field,
/// MiB)` of the trees one worker holds at once, `workers` how many work at once. Every
/// tree may grow to its ceiling, so their sum must fit in [`machine_memory`]. The core
/// accepts up to `MAX_MEMORY_MB` and reads no machine; this is where the two meet.
pub fn check_memory(trees: &[(&str, u32)], workers: usize) -> CliResult {
    check_memory_within(trees, workers, &machine_memory())
}

fn check_memory_within(
    trees: &[(&str, u32)],
    workers: usize,
    machine: &MachineMemory,
) -> CliResult {
    let Some(&(field, largest)) = trees.iter().max_by_key(|t| t.1) else {
        return Ok(());
    };
    let field = format!("{field}.memory-mb");
    let have = format!(
        "{} MiB this machine can give now ({})",
        machine.mib, machine.source
    );
    if u64::from(largest) > machine.mib {
        return Err(Error::range(
            field,
            f64::from(largest),
            format!("a search tree may grow to its ceiling, and this one is above the {have}"),
        )
        .into());
    }
    let per_worker: u64 = trees.iter().map(|t| u64::from(t.1)).sum();
    let total = per_worker.saturating_mul(workers as u64);
    if total > machine.mib {
        let sizes: Vec<String> = trees
            .iter()
            .map(|t| format!("{} {} MiB", t.0, t.1))
            .collect();
        return Err(Error::Inconsistent {
            field: "memory-mb".into(),
            rule: format!(
                "{workers} thread(s), each holding {}, may grow to {total} MiB at once, above the {have}: lower memory-mb or --threads",
                sizes.join(" + ")
            ),
        }
        .into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ceilings_must_fit_the_machine_alone_and_together() {
        let m = MachineMemory {
            mib: 1000,
            source: "a test",
        };
        assert!(check_memory_within(&[("p1", 600), ("p2", 400)], 1, &m).is_ok());
        let e = check_memory_within(&[("p1", 1001)], 1, &m)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("p1.memory-mb = 1001") && e.contains("1000 MiB"),
            "{e}"
        );
        let e = check_memory_within(&[("p1", 600), ("p2", 400)], 2, &m)
            .unwrap_err()
            .to_string();
        assert!(e.contains("2000 MiB") && e.contains("--threads"), "{e}");
        assert!(check_memory_within(&[], 64, &m).is_ok());
        assert!(machine_memory().mib > 0);
    }
}
