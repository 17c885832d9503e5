//! SIGINT and SIGTERM during a run: the first asks the run loop to stop at the next step
//! boundary and finish its output; a second one ends the process at once.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use signal_hook::consts::{SIGINT, SIGTERM};

/// The interrupt handlers of one run (or sweep); a clone sees the same signals.
#[derive(Debug, Clone)]
pub struct InterruptSignal {
    received: Arc<AtomicUsize>,
}

impl InterruptSignal {
    /// Exit code after a second SIGINT (128 + 2).
    pub const SIGINT_EXIT: u8 = 130;
    /// Exit code after a second SIGTERM (128 + 15).
    pub const SIGTERM_EXIT: u8 = 143;

    /// Installs the handlers for SIGINT and SIGTERM.
    pub fn install() -> std::io::Result<Self> {
        let received = Arc::new(AtomicUsize::new(0));
        let pending = Arc::new(AtomicBool::new(false));
        for (signal, code) in [
            (SIGINT, i32::from(Self::SIGINT_EXIT)),
            (SIGTERM, i32::from(Self::SIGTERM_EXIT)),
        ] {
            // Registered first, so it sees the flag as the previous signal left it: the
            // second signal exits, the first only sets the flag.
            signal_hook::flag::register_conditional_shutdown(signal, code, Arc::clone(&pending))?;
            signal_hook::flag::register(signal, Arc::clone(&pending))?;
            signal_hook::flag::register_usize(signal, Arc::clone(&received), signal as usize)?;
        }
        Ok(Self { received })
    }

    /// The signal received so far, if any.
    pub fn received(&self) -> Option<i32> {
        match self.received.load(Ordering::SeqCst) {
            0 => None,
            signal => Some(signal as i32),
        }
    }

    /// The conventional name of `signal`.
    pub fn name(signal: i32) -> &'static str {
        match signal {
            SIGINT => "SIGINT",
            SIGTERM => "SIGTERM",
            _ => "a signal",
        }
    }

    /// The exit code that reports `signal`: 130 for SIGINT, 143 for SIGTERM.
    pub fn exit_code(signal: i32) -> u8 {
        if signal == SIGTERM {
            Self::SIGTERM_EXIT
        } else {
            Self::SIGINT_EXIT
        }
    }
}
