//! Results as CSV in fmpy's layout: a header of quoted names, time (or the abscissa) first.
//! Every file is written under a temporary name beside its place and renamed into it when
//! whole, so a failed write (a full disk) leaves no half file looking valid, and runs writing
//! the same path leave one whole result, the last to finish.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The temporary name `path` is written under: hidden, in the same directory (a rename within
/// one file system is atomic), unique to this process and call, with the same extension (the
/// PNG writer picks its format by it).
fn temporary_name(path: &Path) -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".tmp-{}-{n}-{name}", std::process::id()))
}

fn create_parent(path: &Path) -> Result<(), String> {
    // A bare file name's parent is "", which create_dir_all takes as done.
    match path.parent() {
        Some(dir) => std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display())),
        None => Ok(()),
    }
}

/// Writes `path` through `write`, which writes the file at the path it is given: renamed into
/// place when `write` succeeds, removed when it fails.
pub fn atomically(path: &Path, write: impl FnOnce(&Path) -> Result<(), String>) -> Result<(), String> {
    create_parent(path)?;
    let temporary = temporary_name(path);
    let written = write(&temporary).and_then(|()| std::fs::rename(&temporary, path).map_err(|e| format!("{}: {e}", path.display())));
    if written.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    written
}

pub fn write_text(path: &Path, text: &str) -> Result<(), String> {
    atomically(path, |p| std::fs::write(p, text).map_err(|e| format!("{}: {e}", path.display())))
}

pub fn write_csv(path: &Path, columns: &[&str], rows: &[Vec<f64>]) -> Result<(), String> {
    let mut csv = CsvStream::create(path, columns)?;
    for row in rows {
        csv.row(row)?;
    }
    csv.finish()
}

/// A CSV written a row at a time as a run makes them (memory bounded for any run length),
/// under its temporary name until [`CsvStream::finish`] renames it into place. Dropped
/// unfinished (an error on the way), it removes its temporary file.
pub struct CsvStream {
    path: PathBuf,
    temporary: PathBuf,
    out: Option<std::io::BufWriter<std::fs::File>>,
}

impl CsvStream {
    pub fn create(path: &Path, columns: &[&str]) -> Result<CsvStream, String> {
        create_parent(path)?;
        let temporary = temporary_name(path);
        let file = std::fs::File::create(&temporary).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut stream = CsvStream { path: path.to_path_buf(), temporary, out: Some(std::io::BufWriter::new(file)) };
        let header: Vec<String> = columns.iter().map(|c| format!("\"{c}\"")).collect();
        stream.line(&header.join(","))?;
        Ok(stream)
    }

    fn line(&mut self, text: &str) -> Result<(), String> {
        let out = self.out.as_mut().expect("not finished");
        writeln!(out, "{text}").map_err(|e| format!("{}: {e}", self.path.display()))
    }

    pub fn row(&mut self, row: &[f64]) -> Result<(), String> {
        // `{:?}` prints the shortest text that reads back to the same f64.
        let cells: Vec<String> = row.iter().map(|x| format!("{x:?}")).collect();
        self.line(&cells.join(","))
    }

    /// Flushes, syncs and renames the file into place.
    pub fn finish(mut self) -> Result<(), String> {
        let fail = |e: std::io::Error| format!("{}: {e}", self.path.display());
        let out = self.out.take().expect("finished once");
        let file = out.into_inner().map_err(|e| fail(e.into_error()))?;
        file.sync_all().map_err(fail)?;
        std::fs::rename(&self.temporary, &self.path).map_err(fail)
    }
}

impl Drop for CsvStream {
    fn drop(&mut self) {
        if self.out.take().is_some() {
            let _ = std::fs::remove_file(&self.temporary);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leftovers(dir: &Path) -> Vec<String> {
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).filter(|n| n.starts_with(".tmp-")).collect()
    }

    /// A failed write leaves the previous file as it was and no temporary file; a successful one
    /// replaces it whole.
    #[test]
    fn a_failed_write_leaves_the_old_file_and_no_temporary() {
        let dir = std::env::temp_dir().join(format!("tribodyn-record-{}", std::process::id()));
        let path = dir.join("out.csv");
        write_csv(&path, &["time", "x"], &[vec![0.0, 1.0]]).unwrap();
        let before = std::fs::read_to_string(&path).unwrap();
        assert_eq!(before, "\"time\",\"x\"\n0.0,1.0\n");
        let failed = atomically(&path, |p| {
            std::fs::write(p, "half a fi").unwrap();
            Err("disk full".into())
        });
        assert_eq!(failed.unwrap_err(), "disk full");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
        // An unfinished stream (a run that failed while writing) leaves nothing either.
        let mut stream = CsvStream::create(&path, &["time"]).unwrap();
        stream.row(&[1.0]).unwrap();
        drop(stream);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
        assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
        let mut stream = CsvStream::create(&path, &["time", "x"]).unwrap();
        stream.row(&[0.5, f64::MIN_POSITIVE]).unwrap();
        stream.finish().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "\"time\",\"x\"\n0.5,2.2250738585072014e-308\n");
        assert!(leftovers(&dir).is_empty());
        // A text file, into a folder made for it.
        let summary = dir.join("report").join("summary.txt");
        write_text(&summary, "E6: 4 cycles\n").unwrap();
        assert_eq!(std::fs::read_to_string(&summary).unwrap(), "E6: 4 cycles\n");
        assert!(leftovers(&dir.join("report")).is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
