//! A counting global allocator: the Rust heap's live bytes, so memory figures can tell a leak in
//! our own code from the driver's and the validation layer's C heaps (which resident memory mixes
//! in). The binary installs it (src/main.rs), as does the leak test; without it `live_bytes` is 0.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicI64, Ordering};

static LIVE_BYTES: AtomicI64 = AtomicI64::new(0);

/// Forwards every call to the system allocator unchanged and counts the bytes it holds.
pub struct CountingAllocator;

// SAFETY: every call goes to `System` with the caller's arguments; the counter has no effect on
// the memory handed out.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE_BYTES.fetch_add(layout.size() as i64, Ordering::Relaxed);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE_BYTES.fetch_sub(layout.size() as i64, Ordering::Relaxed);
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        LIVE_BYTES.fetch_add(new as i64 - layout.size() as i64, Ordering::Relaxed);
        System.realloc(ptr, layout, new)
    }
}

/// Bytes the Rust heap holds now (0 when `CountingAllocator` is not the global allocator).
pub fn live_bytes() -> i64 {
    LIVE_BYTES.load(Ordering::Relaxed)
}

/// The most resident memory this process has held so far (Linux's `VmHWM`), in bytes; `None`
/// where the system does not say.
pub fn peak_resident_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}
