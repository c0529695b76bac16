//! A CSV file a run adds rows to (a gauge's, the diagnostics'): the rows since the last
//! flush are held in memory, and each flush rewrites the file atomically as its contents so
//! far, streamed from disk, followed by those rows. A run's records thus hold memory for the
//! rows of one flush interval only, whatever its length, and a file on disk is always
//! complete up to its last flush.

use std::fs::File;
use std::io::{self, BufRead, BufReader, Write};
use std::path::PathBuf;

/// A log's state as a checkpoint stores it.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedLog {
    /// Rows on disk when the checkpoint was written (all of them: it flushes first).
    pub rows: u64,
    /// The first row (a summary reads it).
    pub first: Option<String>,
    /// The last row (a summary and the running maximum of a run-up read it).
    pub last: Option<String>,
}

/// A CSV file with a header and rows added over a run.
#[derive(Debug)]
pub struct CsvLog {
    path: PathBuf,
    header: String,
    /// Rows not yet on disk.
    pending: Vec<String>,
    /// Rows on disk.
    written: u64,
    first: Option<String>,
    last: Option<String>,
}

impl CsvLog {
    /// A new log at `path`: the file and its temporary file an earlier run left there are
    /// removed (they are not this run's).
    pub fn create(path: PathBuf, header: &str) -> io::Result<Self> {
        for stale in [path.clone(), seawall_vtk::tmp_path(&path)] {
            match std::fs::remove_file(&stale) {
                Err(e) if e.kind() != io::ErrorKind::NotFound => {
                    return Err(io::Error::new(
                        e.kind(),
                        format!("{}: {e}", stale.display()),
                    ));
                }
                _ => {}
            }
        }
        Ok(Self {
            path,
            header: header.to_string(),
            pending: Vec::new(),
            written: 0,
            first: None,
            last: None,
        })
    }

    /// The log of a run continued from a checkpoint's `saved`: the file is cut back to its
    /// header and the first `saved.rows` rows (a flush after the checkpoint may have written
    /// more). An error if the file is not there, has another header or fewer rows.
    pub fn resume(path: PathBuf, header: &str, saved: &SavedLog) -> io::Result<Self> {
        let name = |e: String| io::Error::other(format!("{}: {e}", path.display()));
        let file = File::open(&path).map_err(|e| name(e.to_string()))?;
        let mut lines = BufReader::new(file).lines();
        let found = lines.next().transpose()?.unwrap_or_default();
        if found != header {
            return Err(name(format!(
                "the header is `{found}`, expected `{header}` (not this run's file)"
            )));
        }
        let mut count = 0;
        for line in lines.take(saved.rows as usize) {
            line?;
            count += 1;
        }
        if count < saved.rows {
            return Err(name(format!(
                "{count} rows, the checkpoint counts {}: the file is not the run's",
                saved.rows
            )));
        }
        let log = Self {
            path,
            header: header.to_string(),
            pending: Vec::new(),
            written: saved.rows,
            first: saved.first.clone(),
            last: saved.last.clone(),
        };
        log.rewrite(saved.rows)?;
        Ok(log)
    }

    /// Adds a row (without its line end).
    pub fn push(&mut self, row: String) {
        if self.first.is_none() {
            self.first = Some(row.clone());
        }
        self.last = Some(row.clone());
        self.pending.push(row);
    }

    /// Rows so far, on disk or not.
    pub fn len(&self) -> u64 {
        self.written + self.pending.len() as u64
    }

    /// Whether there is no row.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The first row.
    pub fn first(&self) -> Option<&str> {
        self.first.as_deref()
    }

    /// The last row.
    pub fn last(&self) -> Option<&str> {
        self.last.as_deref()
    }

    /// Writes the rows not yet on disk (and the file with its header alone before the first
    /// row).
    pub fn flush(&mut self) -> io::Result<()> {
        if self.pending.is_empty() && self.path.exists() {
            return Ok(());
        }
        self.rewrite(self.written)?;
        self.written += self.pending.len() as u64;
        self.pending.clear();
        Ok(())
    }

    /// The state to put in a checkpoint; the log must be flushed.
    pub fn saved(&self) -> SavedLog {
        debug_assert!(self.pending.is_empty(), "flushed before a checkpoint");
        SavedLog {
            rows: self.len(),
            first: self.first.clone(),
            last: self.last.clone(),
        }
    }

    /// Writes the file atomically as its header, its first `keep` rows on disk and the
    /// pending rows.
    fn rewrite(&self, keep: u64) -> io::Result<()> {
        let old = if keep > 0 {
            Some(BufReader::new(File::open(&self.path)?))
        } else {
            None
        };
        seawall_vtk::write_atomic_with(&self.path, |w| {
            writeln!(w, "{}", self.header)?;
            if let Some(old) = old {
                for line in old.lines().skip(1).take(keep as usize) {
                    writeln!(w, "{}", line?)?;
                }
            }
            for r in &self.pending {
                writeln!(w, "{r}")?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn read(path: &Path) -> String {
        std::fs::read_to_string(path).unwrap()
    }

    /// Rows reach the file at each flush, after those already there; a resumed log cuts
    /// the file back to the checkpoint's rows and goes on from there.
    #[test]
    fn rows_are_appended_at_each_flush_and_a_resume_cuts_back_to_the_checkpoint() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("g.csv");
        std::fs::write(&path, "stale\n").unwrap();
        let mut log = CsvLog::create(path.clone(), "time_s,v").unwrap();
        assert!(!path.exists());
        log.flush().unwrap();
        assert_eq!(read(&path), "time_s,v\n");
        log.push("0,1".into());
        log.push("1,2".into());
        log.flush().unwrap();
        let saved = log.saved();
        log.push("2,3".into());
        log.flush().unwrap();
        assert_eq!(read(&path), "time_s,v\n0,1\n1,2\n2,3\n");
        assert_eq!(
            (log.len(), log.first(), log.last()),
            (3, Some("0,1"), Some("2,3"))
        );

        let mut back = CsvLog::resume(path.clone(), "time_s,v", &saved).unwrap();
        assert_eq!(read(&path), "time_s,v\n0,1\n1,2\n");
        assert_eq!((back.len(), back.last()), (2, Some("1,2")));
        back.push("2,4".into());
        back.flush().unwrap();
        assert_eq!(read(&path), "time_s,v\n0,1\n1,2\n2,4\n");

        let more = SavedLog {
            rows: 9,
            ..saved.clone()
        };
        let err = CsvLog::resume(path.clone(), "time_s,v", &more).unwrap_err();
        assert!(
            err.to_string().contains("3 rows, the checkpoint counts 9"),
            "{err}"
        );
        let err = CsvLog::resume(path, "time_s,p", &saved).unwrap_err();
        assert!(err.to_string().contains("expected `time_s,p`"), "{err}");
    }
}
