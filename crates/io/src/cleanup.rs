//! What an interrupted process leaves behind: nothing.
//!
//! Every temporary file and folder spdeshape makes (the sibling an output is written to
//! before its rename, TetGen's working folder) and every child process it runs are
//! registered here while they exist. The binary's signal handler (SIGINT, SIGTERM, SIGHUP)
//! calls [`interrupt`], which removes them, stops the children and exits. Creation,
//! registration and the final renames happen under one lock that [`interrupt`] takes and
//! never releases, so an interruption sees either no temporary yet, or one it removes, or
//! outputs already complete: never a partial file, and never half of a multi-file output.
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Child, Command};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

#[derive(Default)]
struct Registry {
    files: Vec<PathBuf>,
    dirs: Vec<PathBuf>,
    children: Vec<u32>,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    files: Vec::new(),
    dirs: Vec::new(),
    children: Vec::new(),
});

static COUNTER: AtomicU64 = AtomicU64::new(0);

fn lock() -> MutexGuard<'static, Registry> {
    // A panic while holding the lock leaves the registry usable: it is a list of paths.
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

/// A fresh name in `dir`: `.spdeshape-PID-N` + `suffix` (hidden, and unique in this
/// process; `create_new` guards against anything else).
fn fresh(dir: &Path, suffix: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    dir.join(format!(".spdeshape-{}-{n}{suffix}", std::process::id()))
}

/// The folder of `target` (`.` for a bare file name).
fn folder_of(target: &Path) -> PathBuf {
    match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A registered temporary file beside the output it will become. Dropped without
/// [`persist_all`], it is removed.
pub struct TempFile {
    path: PathBuf,
    file: File,
}

impl TempFile {
    /// Creates `.spdeshape-PID-N.tmp` (or with `suffix`) in the folder of `target`.
    ///
    /// # Errors
    /// The file cannot be created there.
    pub fn beside(target: &Path, suffix: &str) -> std::io::Result<TempFile> {
        let dir = folder_of(target);
        let mut reg = lock();
        let path = fresh(&dir, suffix);
        let file = File::options().write(true).create_new(true).open(&path)?;
        reg.files.push(path.clone());
        Ok(TempFile { path, file })
    }

    /// Its path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The open file (writers that open the path themselves may ignore it).
    pub fn file(&mut self) -> &mut File {
        &mut self.file
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let mut reg = lock();
        if let Some(i) = reg.files.iter().position(|p| *p == self.path) {
            reg.files.swap_remove(i);
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// Renames every temporary into its target, all under the lock: an interruption sees all
/// of them renamed or none.
///
/// # Errors
/// The first rename that fails, with its target; the temporaries not yet renamed are
/// removed when dropped.
pub fn persist_all(items: Vec<(TempFile, PathBuf)>) -> Result<(), (std::io::Error, PathBuf)> {
    let mut reg = lock();
    // Renamed temporaries are unregistered here and dropped after the lock is released
    // (their `Drop` takes the lock, and finds nothing left to remove).
    let mut renamed = Vec::with_capacity(items.len());
    let mut failed = None;
    let mut rest = items.into_iter();
    for (tmp, target) in rest.by_ref() {
        if let Err(e) = std::fs::rename(&tmp.path, &target) {
            failed = Some((e, target));
            renamed.push(tmp);
            break;
        }
        if let Some(i) = reg.files.iter().position(|p| *p == tmp.path) {
            reg.files.swap_remove(i);
        }
        renamed.push(tmp);
    }
    drop(reg);
    drop(renamed);
    drop(rest);
    failed.map_or(Ok(()), Err)
}

/// A registered temporary folder (in the system's temporary folder), removed with its
/// contents when dropped, unless [`TempDir::keep`] was called.
pub struct TempDir {
    path: PathBuf,
    keep: bool,
}

impl TempDir {
    /// Creates `.spdeshape-PID-N.d` in the system's temporary folder.
    ///
    /// # Errors
    /// The folder cannot be created.
    pub fn new() -> std::io::Result<TempDir> {
        let mut reg = lock();
        let path = fresh(&std::env::temp_dir(), ".d");
        std::fs::create_dir(&path)?;
        reg.dirs.push(path.clone());
        Ok(TempDir { path, keep: false })
    }

    /// Its path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Keeps the folder after the process (for debugging): no longer removed, even when
    /// interrupted.
    pub fn keep(&mut self) {
        self.keep = true;
        let mut reg = lock();
        reg.dirs.retain(|d| *d != self.path);
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if self.keep {
            return;
        }
        let mut reg = lock();
        reg.dirs.retain(|d| *d != self.path);
        let _ = std::fs::remove_dir_all(&self.path);
    }
}

/// A registered child process: stopped by [`interrupt`] while the guard lives.
pub struct ChildGuard(u32);

impl Drop for ChildGuard {
    fn drop(&mut self) {
        lock().children.retain(|&c| c != self.0);
    }
}

/// Spawns `cmd` and registers the child, under the lock (so an interruption cannot fall
/// between the two).
///
/// # Errors
/// The spawn's error.
pub fn spawn(cmd: &mut Command) -> std::io::Result<(Child, ChildGuard)> {
    let mut reg = lock();
    let child = cmd.spawn()?;
    let id = child.id();
    reg.children.push(id);
    Ok((child, ChildGuard(id)))
}

/// What an interruption removed: temporary files, folders, child processes stopped.
pub fn pending() -> (usize, usize, usize) {
    let reg = lock();
    (reg.files.len(), reg.dirs.len(), reg.children.len())
}

/// Removes every registered temporary, stops every registered child (SIGKILL) and exits
/// with `code`, after printing `message` as one line on stderr. Takes the lock and never
/// gives it back, so no temporary can be created or renamed after the clean-up.
pub fn interrupt(code: i32, message: &str) -> ! {
    let reg = lock();
    for &pid in &reg.children {
        #[cfg(unix)]
        if let Some(p) = rustix::process::Pid::from_raw(pid as i32) {
            let _ = rustix::process::kill_process(p, rustix::process::Signal::KILL);
        }
        #[cfg(not(unix))]
        let _ = pid;
    }
    for f in &reg.files {
        let _ = std::fs::remove_file(f);
    }
    for d in &reg.dirs {
        let _ = std::fs::remove_dir_all(d);
    }
    eprintln!("{message}");
    std::process::exit(code);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporaries_are_registered_until_renamed_or_dropped() {
        let d = tempfile::tempdir().unwrap();
        let target = d.path().join("out.txt");
        let mut t = TempFile::beside(&target, ".tmp").unwrap();
        std::io::Write::write_all(t.file(), b"x").unwrap();
        let name = t.path().file_name().unwrap().to_string_lossy().to_string();
        assert!(
            name.starts_with(&format!(".spdeshape-{}-", std::process::id())),
            "{name}"
        );
        assert!(lock().files.contains(&t.path().to_path_buf()));
        let p = t.path().to_path_buf();
        persist_all(vec![(t, target.clone())]).unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"x");
        assert!(!p.exists() && !lock().files.contains(&p));
        // Dropped: removed and unregistered.
        let t = TempFile::beside(&target, ".tmp").unwrap();
        let p = t.path().to_path_buf();
        drop(t);
        assert!(!p.exists() && !lock().files.contains(&p));
        let dir = TempDir::new().unwrap();
        let p = dir.path().to_path_buf();
        std::fs::write(p.join("a"), b"y").unwrap();
        drop(dir);
        assert!(!p.exists());
    }
}
