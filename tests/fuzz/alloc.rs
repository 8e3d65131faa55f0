//! A tracking global allocator: counts the live bytes of the whole process and, while an
//! input runs ("armed"), refuses any allocation that would take them more than a limit
//! beyond what was live when the input started.
//!
//! Why refuse rather than panic: a global allocator must not unwind (that is undefined
//! behaviour), so the only safe ways out of an over-limit request are to return null or to
//! abort. Returning null is what a machine with `limit` bytes would do: code that uses
//! `try_reserve` gets its error and may report it cleanly (that is correct behaviour, not a
//! finding), and code that does not goes through `handle_alloc_error`, which prints
//! "memory allocation of N bytes failed" and aborts the process. The harness runs every
//! in-process target in a worker process for exactly this reason: the supervisor sees the
//! abort, reads the input that caused it from the worker's state file, records an OOM
//! finding and starts a fresh worker.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering::Relaxed};

/// The allocator (installed with `#[global_allocator]` in `main.rs`).
pub struct Tracking;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static LIMIT: AtomicUsize = AtomicUsize::new(usize::MAX);
static BASE: AtomicUsize = AtomicUsize::new(0);
static ARMED: AtomicBool = AtomicBool::new(false);
static REFUSED: AtomicUsize = AtomicUsize::new(0);

fn reserve(n: usize) -> bool {
    let now = LIVE.fetch_add(n, Relaxed).saturating_add(n);
    if ARMED.load(Relaxed) && now.saturating_sub(BASE.load(Relaxed)) > LIMIT.load(Relaxed) {
        LIVE.fetch_sub(n, Relaxed);
        REFUSED.store(n, Relaxed);
        return false;
    }
    PEAK.fetch_max(now, Relaxed);
    true
}

fn release(n: usize) {
    LIVE.fetch_sub(n, Relaxed);
}

unsafe impl GlobalAlloc for Tracking {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !reserve(layout.size()) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.alloc(layout) };
        if p.is_null() {
            release(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if !reserve(layout.size()) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.alloc_zeroed(layout) };
        if p.is_null() {
            release(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        release(layout.size());
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let old = layout.size();
        if new_size > old && !reserve(new_size - old) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if p.is_null() {
            if new_size > old {
                release(new_size - old);
            }
        } else if new_size < old {
            release(old - new_size);
        }
        p
    }
}

/// Starts enforcing `limit` live bytes beyond those live now (for one input) and resets
/// the peak.
pub fn arm(limit: usize) {
    LIMIT.store(limit, Relaxed);
    BASE.store(LIVE.load(Relaxed), Relaxed);
    PEAK.store(LIVE.load(Relaxed), Relaxed);
    REFUSED.store(0, Relaxed);
    ARMED.store(true, Relaxed);
}

/// Stops enforcing the limit; returns the peak of live bytes since [`arm`] and the size of
/// the last refused request (0 if none was refused).
pub fn disarm() -> (usize, usize) {
    ARMED.store(false, Relaxed);
    (PEAK.load(Relaxed), REFUSED.load(Relaxed))
}

/// Live bytes now.
pub fn live() -> usize {
    LIVE.load(Relaxed)
}
