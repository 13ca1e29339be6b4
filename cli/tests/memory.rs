//! Accepted jobs are bounded in memory: output streamed, the star-shape scan's samples held
//! about a ray at a time. A child's `ru_maxrss` counts the memory of the process that started
//! it (Linux carries the parent's high-water mark across the `exec`), so these tests are a
//! binary of their own: no other test of the same process fills its memory while they run.

mod common;

use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_vertebra");

/// Waits for `child` (reaping it) and returns its exit status and peak resident memory (KiB,
/// `ru_maxrss` from `wait4`).
fn wait_peak(child: &std::process::Child) -> (i32, u64) {
    let mut status = 0;
    // SAFETY: a plain libc call on our own child's pid, with valid out-pointers.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as libc::pid_t);
    (status, usage.ru_maxrss as u64)
}

/// Peak resident memory (KiB, the child's `ru_maxrss` from `wait4`, which reaps it) and stdout
/// size of a run.
#[allow(clippy::zombie_processes)]
fn peak_kib_and_output(args: &[&str]) -> (u64, u64) {
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut bytes = 0u64;
    let mut buf = vec![0u8; 1 << 16];
    loop {
        match std::io::Read::read(&mut stdout, &mut buf).unwrap() {
            0 => break,
            n => bytes += n as u64,
        }
    }
    let (status, peak) = wait_peak(&child);
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "{args:?}"
    );
    (peak, bytes)
}

#[test]
fn output_is_streamed_so_memory_stays_below_the_output_size() {
    // About 200 MB of JSON from a 2.6e7-unit job (within the budget).
    let (peak, bytes) = peak_kib_and_output(&["map", "--resolution", "1000", "--pretty"]);
    eprintln!("map --resolution 1000 --pretty: peak {peak} KiB, output {bytes} bytes");
    assert!(bytes > 100_000_000, "{bytes}");
    assert!(
        peak * 1024 < bytes / 2,
        "peak {peak} KiB for {bytes} bytes of output"
    );
    let (peak, bytes) = peak_kib_and_output(&["swim", "--duration", "100", "--format", "csv"]);
    eprintln!("swim --duration 100 --format csv: peak {peak} KiB, output {bytes} bytes");
    assert!(
        peak * 1024 < 2 * bytes,
        "peak {peak} KiB for {bytes} bytes of output"
    );
    let (peak, bytes) = peak_kib_and_output(&["surface", "--rays", "720"]);
    eprintln!("surface --rays 720: peak {peak} KiB, output {bytes} bytes");
    assert!(
        peak * 1024 < 2 * bytes,
        "peak {peak} KiB for {bytes} bytes of output"
    );
}

#[test]
fn a_fine_star_scan_holds_about_one_rays_samples() {
    // 5000 rays scanned 0.001° apart to 360° past their boundary: about 1.8e9 samples a
    // slice, within the budget. The scan's queue held every sample of a slice (32 bytes
    // each): 2.2 GB three seconds in, then aborted. It holds about one ray's (12 MB) now.
    let mut child = Command::new(BIN)
        .args(common::fine_scan_workspace("5000"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_secs(3));
    assert!(child.try_wait().unwrap().is_none(), "finished early");
    child.kill().unwrap();
    let (_, peak) = wait_peak(&child);
    eprintln!("workspace --rays 5000 --star-scan-step-deg 0.001: peak {peak} KiB after 3 s");
    assert!(peak < 200 * 1024, "peak {peak} KiB");
}
