//! Every accepted input fits: the worst inputs the CLI accepts run in memory bounded by
//! design, measured as the child process's peak resident set (`wait4`'s `ru_maxrss`).
//! Each test states its ceiling; the figures are in docs/performance.md.
#![cfg(all(not(target_arch = "wasm32"), target_os = "linux"))]

use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_dogfight");
const MIB: u64 = 1 << 20;

/// One measurement at a time, and this process itself never holds much: a child
/// started with vfork reports the parent's high-water mark as its own until it execs,
/// so a big buffer here, or another test's, would count against the child.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Runs the CLI with stdout and stderr discarded; returns the exit code and the peak
/// resident set, bytes.
fn peak(args: &[&str]) -> (i32, u64) {
    let (code, rss, _) = peak_and_stderr(args);
    (code, rss)
}

/// [`peak`] and what the CLI wrote on stderr (through a file: a pipe read after the
/// child ends could fill and stall it).
fn peak_and_stderr(args: &[&str]) -> (i32, u64, String) {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let err_path = std::env::temp_dir().join(format!("bounds-stderr-{}", std::process::id()));
    let err_file = std::fs::File::create(&err_path).unwrap();
    let child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::null())
        .stderr(err_file)
        .spawn()
        .expect("the CLI starts");
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: rusage is plain data, zero is a valid value; wait4 fills it for `pid`,
    // our own child, which std has not reaped (we never call child.wait()).
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(r, pid, "wait4 failed");
    std::mem::forget(child);
    let code = if libc::WIFEXITED(status) {
        libc::WEXITSTATUS(status)
    } else {
        -1
    };
    // ru_maxrss is in KiB on Linux.
    let rss = usage.ru_maxrss as u64 * 1024;
    eprintln!(
        "FIGURE: peak {:.1} MiB: dogfight {}",
        rss as f64 / MIB as f64,
        args.join(" ")
    );
    let err = std::fs::read_to_string(&err_path).unwrap_or_default();
    let _ = std::fs::remove_file(&err_path);
    (code, rss, err)
}

/// The CLI's own footprint: a game that allocates nothing to speak of.
fn baseline() -> u64 {
    let (code, rss) = peak(&["play", "--p1", "hold", "--p2", "hold", "--k-game", "1"]);
    assert_eq!(code, 0);
    rss
}

#[test]
fn a_search_tree_stops_at_its_memory_ceiling() {
    let base = baseline();
    // 600,000 iterations would add 600,000 nodes (about 275 MB); the default ceiling
    // of 128 MiB holds about 290,000.
    let (code, rss) = peak(&[
        "play",
        "--p1",
        "smcts:horizon=1,iterations=600000",
        "--p2",
        "hold",
        "--k-game",
        "1",
    ]);
    assert_eq!(code, 0);
    assert!(
        rss <= base + 128 * MIB + 8 * MIB,
        "peak {} MiB over a baseline of {} MiB",
        rss / MIB,
        base / MIB
    );
    // A smaller ceiling is honoured as tightly.
    let (code, rss) = peak(&[
        "play",
        "--p1",
        "smcts:horizon=1,iterations=200000,memory-mb=8",
        "--p2",
        "hold",
        "--k-game",
        "1",
    ]);
    assert_eq!(code, 0);
    assert!(rss <= base + 8 * MIB + 4 * MIB, "peak {} MiB", rss / MIB);
}

#[test]
fn a_long_game_with_every_substep_streams_its_json() {
    let base = baseline();
    // 50,000 maneuvers of 20 substeps: a million substeps, about 200 MB of JSON (held
    // as a JSON tree it took 2.7 GB).
    let (code, rss) = peak(&[
        "play",
        "--p1",
        "hold",
        "--p2",
        "hold",
        "--k-game",
        "50000",
        "--json",
        "--substeps",
    ]);
    assert_eq!(code, 0);
    assert!(rss <= base + 32 * MIB, "peak {} MiB", rss / MIB);
}

#[test]
fn a_study_keeps_counts_not_rows() {
    let base = baseline();
    let csv = std::env::temp_dir().join(format!("bounds-{}.csv", std::process::id()));
    let out = std::env::temp_dir().join(format!("bounds-{}.json", std::process::id()));
    // 100,000 games (their rows were ~15 MB in memory, their JSON twice that; peak RSS
    // grew with the games), streamed to both files.
    let (code, rss) = peak(&[
        "study",
        "--p1",
        "hold",
        "--p2",
        "hold",
        "--k-game",
        "1",
        "--games",
        "100000",
        "--csv",
        csv.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert!(rss <= base + 8 * MIB, "peak {} MiB", rss / MIB);
    // Counted as a stream: see ONE_AT_A_TIME.
    use std::io::BufRead;
    let rows = std::io::BufReader::new(std::fs::File::open(&csv).unwrap())
        .lines()
        .count();
    assert_eq!(rows, 100_001, "header and one row per game");
    // Merging the file streams too.
    let (code, rss) = peak(&["merge", out.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(rss <= base + 8 * MIB, "merge peak {} MiB", rss / MIB);
    let _ = std::fs::remove_file(&csv);
    let _ = std::fs::remove_file(&out);
}

#[test]
fn merge_reads_endless_input_in_bounded_memory() {
    let base = baseline();
    let (code, rss) = peak(&["merge", "/dev/zero"]);
    assert_eq!(code, 2, "refused");
    assert!(rss <= base + 16 * MIB, "peak {} MiB", rss / MIB);
    // One giant string (a 100 MB token) is refused before it is buffered.
    let big = std::env::temp_dir().join(format!("bounds-big-{}.json", std::process::id()));
    {
        use std::io::Write;
        let mut f = std::io::BufWriter::new(std::fs::File::create(&big).unwrap());
        f.write_all(b"{\"version\":\"").unwrap();
        let chunk = [b'a'; 1 << 16];
        for _ in 0..1600 {
            f.write_all(&chunk).unwrap();
        }
        f.write_all(b"\"}").unwrap();
    }
    let (code, rss) = peak(&["merge", big.to_str().unwrap()]);
    let _ = std::fs::remove_file(&big);
    assert_eq!(code, 2, "refused");
    assert!(rss <= base + 16 * MIB, "peak {} MiB", rss / MIB);
}

#[test]
fn thread_counts_are_capped_at_a_multiple_of_the_cores() {
    let base = baseline();
    let (code, rss) = peak(&[
        "study",
        "--case",
        "I",
        "--games",
        "8",
        "--threads",
        "100000",
    ]);
    assert_eq!(code, 0);
    // 100,000 threads would reserve gigabytes of stacks.
    assert!(rss <= base + 64 * MIB, "peak {} MiB", rss / MIB);
    let out = Command::new(BIN)
        .args([
            "study",
            "--case",
            "I",
            "--games",
            "2",
            "--threads",
            "100000",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("capped at"), "{err}");
}

/// What this machine can give now, MiB (the figure the CLI reads too).
fn available_mib() -> u64 {
    let text = std::fs::read_to_string("/proc/meminfo").unwrap();
    let line = text
        .lines()
        .find(|l| l.starts_with("MemAvailable:"))
        .expect("a kernel with MemAvailable");
    let kb: u64 = line
        .trim_start_matches("MemAvailable:")
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .unwrap();
    kb / 1024
}

#[test]
fn a_memory_ceiling_above_the_machine_is_refused_in_one_line() {
    use smcts_dogfight::search::MAX_MEMORY_MB;
    let base = baseline();
    let most = MAX_MEMORY_MB.to_string();
    if available_mib() >= u64::from(MAX_MEMORY_MB) {
        eprintln!("FIGURE: skipped: this machine can give the largest ceiling");
        return;
    }
    let policy = format!("smcts:memory-mb={most}");
    let tactic = format!("smcts-m:memory-mb={most},iterations=10000000000");
    let runs: [&[&str]; 5] = [
        &["play", "--p1", &tactic, "--p2", "mg"],
        &["game", "exploitability", "brps", "--policy", &policy],
        &["game", "converge", "brps", "--policy", &policy],
        &[
            "game",
            "tournament",
            "brps",
            "--p1",
            &policy,
            "--p2",
            "smcts",
            "--games",
            "2",
        ],
        &[
            "study",
            "--p1",
            "smcts-m",
            "--games",
            "2",
            "--memory-mb",
            &most,
        ],
    ];
    for args in runs {
        let (code, rss, err) = peak_and_stderr(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("error: ") && err.contains(&format!("memory-mb = {most}")),
            "{args:?}: {err}"
        );
        assert!(err.contains("MiB this machine can give"), "{args:?}: {err}");
        assert!(rss <= base + 16 * MIB, "{args:?}: peak {} MiB", rss / MIB);
    }
    // Ceilings that fit one by one but not all at once: two threads, each holding
    // both players' trees.
    let each = (available_mib() * 2 / 3).to_string();
    let args = [
        "study",
        "--p1",
        "smcts",
        "--p2",
        "smcts",
        "--games",
        "2",
        "--threads",
        "2",
        "--memory-mb",
        &each,
    ];
    let (code, rss, err) = peak_and_stderr(&args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("2 thread(s)") && err.contains("--threads"),
        "{err}"
    );
    assert!(rss <= base + 16 * MIB, "peak {} MiB", rss / MIB);
    // A ceiling the machine has is taken, and a normal search runs within it.
    let (code, rss, err) = peak_and_stderr(&[
        "play",
        "--p1",
        "smcts-m:iterations=20000,memory-mb=64",
        "--p2",
        "mg",
        "--k-game",
        "2",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(rss <= base + 64 * MIB + 8 * MIB, "peak {} MiB", rss / MIB);
}
