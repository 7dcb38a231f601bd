//! Memory estimates before large allocations (docs/reference.md, "Memory and size limits").
//!
//! A solver that is about to allocate something large (a Lanczos basis, eigenvectors for a
//! large `k`, a dense problem, a Cholesky factor, neighbour lists) calls [`reserve`] with
//! its estimate first. Above the limit ([`set_limit`], by default the memory the machine has
//! available, `MemAvailable` in `/proc/meminfo`) it gets [`SparseError::Memory`] at once,
//! instead of the allocator failing (or the kernel's OOM killer stopping the process) minutes
//! later. An observer ([`set_observer`]) sees every estimate (the command line's
//! `--verbose`). The limit is per estimate, not a running total: each is one allocation
//! that must fit on its own.
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::RwLock;

use crate::SparseError;

/// `0`: no explicit limit (the machine's available memory is used).
static LIMIT: AtomicU64 = AtomicU64::new(0);

/// What is told of each estimate.
type Observer = Box<dyn Fn(&Estimate<'_>) + Send + Sync>;

static OBSERVER: RwLock<Option<Observer>> = RwLock::new(None);

/// One estimate, as [`reserve`] saw it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate<'a> {
    /// What is to be allocated, in the user's terms.
    pub what: &'a str,
    /// Its estimated size.
    pub bytes: u64,
    /// The limit it was checked against (`None`: no limit known).
    pub limit: Option<u64>,
    /// Where the limit comes from: `"--max-memory"` or `"the available memory"`.
    pub by: &'static str,
}

/// Sets the limit for every later estimate (`None`: the machine's available memory).
pub fn set_limit(bytes: Option<u64>) {
    LIMIT.store(bytes.unwrap_or(0), Ordering::Relaxed);
}

/// Sets (or with `None` removes) the observer told of every estimate.
pub fn set_observer(f: Option<Observer>) {
    if let Ok(mut o) = OBSERVER.write() {
        *o = f;
    }
}

/// `MemAvailable` of `/proc/meminfo`, in bytes; `None` where there is no such file.
/// (Ten lines for one number: not worth a system-information crate.)
pub fn available() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/meminfo").ok()?;
    parse_meminfo(&s)
}

fn parse_meminfo(s: &str) -> Option<u64> {
    let line = s.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kib.checked_mul(1024)
}

/// Peak resident memory of this process (Linux `VmHWM`), in MiB; `None` elsewhere.
pub fn peak_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// `bytes` as a short human size (`1.5 GiB`).
pub fn human(bytes: u64) -> String {
    let b = bytes as f64;
    let units = [("GiB", 1u64 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)];
    for (name, size) in units {
        if bytes >= size {
            return format!("{:.1} {name}", b / size as f64);
        }
    }
    format!("{bytes} B")
}

/// Parses a size: a number with an optional `K`, `M`, `G` or `T` suffix (powers of 1024,
/// an optional trailing `B` or `iB`), e.g. `512M`, `8G`, `1.5GiB`, `1000000`.
///
/// # Errors
/// [`SparseError::Parameter`] for anything else.
pub fn parse_size(s: &str) -> Result<u64, SparseError> {
    let t = s.trim();
    let bad = || {
        SparseError::Parameter(format!(
            "cannot read the size {s:?}: give a number of bytes with an optional K, M, G or T (e.g. 8G)"
        ))
    };
    let upper = t.to_ascii_uppercase();
    let body = upper
        .strip_suffix("IB")
        .or_else(|| upper.strip_suffix('B'))
        .unwrap_or(&upper);
    let (num, scale) = match body.chars().last() {
        Some('K') => (&body[..body.len() - 1], 1u64 << 10),
        Some('M') => (&body[..body.len() - 1], 1 << 20),
        Some('G') => (&body[..body.len() - 1], 1 << 30),
        Some('T') => (&body[..body.len() - 1], 1 << 40),
        _ => (body, 1),
    };
    let x: f64 = num.trim().parse().map_err(|_| bad())?;
    if !(x > 0.0 && x.is_finite()) {
        return Err(bad());
    }
    let bytes = x * scale as f64;
    if bytes >= u64::MAX as f64 {
        return Err(bad());
    }
    Ok(bytes as u64)
}

/// Checks that `bytes` (for `what`, in the user's terms, e.g. "the Lanczos basis of 120
/// vectors") fits the limit, and tells the observer.
///
/// # Errors
/// [`SparseError::Memory`] above the limit.
pub fn reserve(what: &str, bytes: u64) -> Result<(), SparseError> {
    let explicit = LIMIT.load(Ordering::Relaxed);
    let (limit, by) = if explicit > 0 {
        (Some(explicit), "--max-memory")
    } else {
        (available(), "the available memory")
    };
    if let Ok(o) = OBSERVER.read() {
        if let Some(f) = o.as_ref() {
            f(&Estimate {
                what,
                bytes,
                limit,
                by,
            });
        }
    }
    match limit {
        Some(l) if bytes > l => Err(SparseError::Memory {
            what: what.to_string(),
            needed: human(bytes),
            limit: human(l),
            by,
        }),
        _ => Ok(()),
    }
}

/// `count` values of `size` bytes, saturating (estimates of absurd requests must not wrap).
pub fn bytes_of(count: u128, size: u128) -> u64 {
    (count.saturating_mul(size)).min(u64::MAX as u128) as u64
}

#[cfg(all(target_os = "linux", target_env = "gnu"))]
extern "C" {
    fn malloc_trim(pad: usize) -> i32;
}

/// Hands freed heap memory back to the system (glibc's `malloc_trim`; elsewhere nothing).
///
/// glibc keeps freed blocks below its mmap threshold in the heap, and raises that
/// threshold (up to 32 MiB) each time a larger block is freed: after reading a mesh the
/// tens-of-megabyte matrices of an analysis live in the heap, and what they leave when freed
/// stays resident beside the factor and the Krylov basis allocated next unless it is
/// trimmed. A trim costs a walk of the heap's free lists (under a millisecond here).
pub fn trim() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    #[allow(unsafe_code)]
    // SAFETY: malloc_trim takes no pointer and only releases free pages of the heap.
    unsafe {
        malloc_trim(0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_and_print() {
        assert_eq!(parse_size("512M").unwrap(), 512 << 20);
        assert_eq!(parse_size("8g").unwrap(), 8 << 30);
        assert_eq!(parse_size("1.5GiB").unwrap(), 3 << 29);
        assert_eq!(parse_size("1000").unwrap(), 1000);
        assert_eq!(parse_size("2KB").unwrap(), 2048);
        for bad in ["", "G", "-1G", "lots", "1e30T", "0"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
        assert_eq!(human(3 << 29), "1.5 GiB");
        assert_eq!(human(100), "100 B");
        assert_eq!(
            parse_meminfo("MemTotal: 100 kB\nMemAvailable:   2048 kB\n"),
            Some(2 << 20)
        );
        assert_eq!(parse_meminfo("MemTotal: 100 kB\n"), None);
        assert_eq!(bytes_of(u128::MAX, 8), u64::MAX);
    }
}
