//! Ctrl-C for long jobs: once [`install`]ed, SIGINT sets a flag that the job checks between
//! slices, map rows or swim samples ([`check`], [`requested`]) and stops with exit status 130
//! and one line on stderr.

use crate::error::CliError;
use std::sync::atomic::{AtomicBool, Ordering};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

extern "C" fn on_sigint(_signal: libc::c_int) {
    // Only an atomic store: async-signal-safe.
    INTERRUPTED.store(true, Ordering::SeqCst);
}

/// From now on SIGINT sets the flag instead of killing the process.
pub fn install() {
    let handler: extern "C" fn(libc::c_int) = on_sigint;
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe; `signal` has
    // no other precondition.
    unsafe {
        libc::signal(libc::SIGINT, handler as libc::sighandler_t);
    }
}

/// True once SIGINT has arrived.
pub fn requested() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}

/// The interrupt error once SIGINT has arrived.
pub fn check() -> Result<(), CliError> {
    if INTERRUPTED.load(Ordering::SeqCst) {
        Err(CliError::interrupted())
    } else {
        Ok(())
    }
}
