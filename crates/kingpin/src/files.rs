//! Files at the boundary: reading with the path in the error, atomic writes, and the guards that
//! keep a run from losing data (an output that is one of the inputs, an output that cannot be
//! written, found before any work).

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// Read a text file, naming it on error.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::io("read", path, e))
}

/// Parse `text`, read from `path`, as TOML into `T`, naming the file (and the line and key
/// toml's error gives) on error.
pub fn parse_toml<T: serde::de::DeserializeOwned>(text: &str, path: &Path) -> Result<T> {
    toml::from_str(text).map_err(|e| Error::invalid(format!("{}: {e}", path.display())))
}

/// Read a TOML file into `T` ([`read_text`], then [`parse_toml`]).
pub fn read_toml<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T> {
    parse_toml(&read_text(path)?, path)
}

/// Write `text` to `path` atomically: a temporary file beside it, then a rename (an interrupted
/// run leaves the old file or the new one, never half of one).
pub fn write_atomic(path: &Path, text: &[u8]) -> Result<()> {
    let tmp = temporary(path);
    std::fs::write(&tmp, text).map_err(|e| Error::io("write", &tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io("write", path, e)
    })
}

/// A file written atomically as a stream: into a temporary file beside it, renamed over it by
/// [`AtomicFile::commit`]. Dropped without a commit (an error on the way), the temporary file
/// is removed and the old file, if any, stays as it was.
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<std::io::BufWriter<std::fs::File>>,
}

impl AtomicFile {
    /// Start writing `path`.
    pub fn create(path: &Path) -> Result<AtomicFile> {
        let tmp = temporary(path);
        let file = std::fs::File::create(&tmp).map_err(|e| Error::io("write", &tmp, e))?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            tmp,
            file: Some(std::io::BufWriter::with_capacity(1 << 20, file)),
        })
    }

    /// Flush and put the file in place.
    pub fn commit(mut self) -> Result<()> {
        if let Some(f) = self.file.take() {
            // no fsync, as write_atomic: the rename is what makes it all or nothing here
            f.into_inner().map_err(|e| Error::io("write", &self.tmp, e.into_error()))?;
        }
        std::fs::rename(&self.tmp, &self.path).map_err(|e| Error::io("write", &self.path, e))
    }
}

impl std::io::Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.file {
            Some(f) => f.write(buf),
            None => Err(std::io::Error::other("committed")),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        match &mut self.file {
            Some(f) => f.write_all(buf),
            None => Err(std::io::Error::other("committed")),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.file {
            Some(f) => f.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

fn temporary(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.kingpin-tmp"))
}

/// The canonical form of a path that may not exist yet: links and `.`/`..` resolved in its
/// folder, the file name kept.
pub fn canonical(path: &Path) -> PathBuf {
    if let Ok(p) = std::fs::canonicalize(path) {
        return p;
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    match (std::fs::canonicalize(parent), path.file_name()) {
        (Ok(dir), Some(name)) => dir.join(name),
        _ => path.to_path_buf(),
    }
}

/// Refuse, before any work, to write an output over one of the inputs (compared as canonical
/// paths, so `./a.tir`, `dir/../a.tir` and links are the same file).
pub fn refuse_overwrite(outputs: &[&Path], inputs: &[&Path]) -> Result<()> {
    for out in outputs {
        let o = canonical(out);
        if let Some(i) = inputs.iter().find(|i| canonical(i) == o) {
            return Err(Error::invalid(format!(
                "refusing to write {}: it is the input {} (give another output path)",
                out.display(),
                i.display()
            )));
        }
    }
    for (k, a) in outputs.iter().enumerate() {
        if let Some(b) = outputs[k + 1..].iter().find(|b| canonical(b) == canonical(a)) {
            return Err(Error::invalid(format!(
                "two outputs are the same file: {} and {}",
                a.display(),
                b.display()
            )));
        }
    }
    Ok(())
}

/// Fail before any work if `path` cannot be written: its folder must exist and take a new file,
/// and it must not be a folder itself.
pub fn check_writable(path: &Path) -> Result<()> {
    if path.is_dir() {
        return Err(Error::invalid(format!("cannot write {}: it is a folder", path.display())));
    }
    let tmp = temporary(path);
    std::fs::write(&tmp, b"").map_err(|e| Error::io("write", path, e))?;
    let _ = std::fs::remove_file(&tmp);
    Ok(())
}

/// Fail before any work if the report folder cannot be made or written into, or if one of the
/// `inputs` lies in it under a name a report writes (`index.html`, `01-fy-vs-alpha.csv`, ...:
/// [`kingpin_report::html::writes`]), which the report would replace.
pub fn check_folder(dir: &Path, inputs: &[&Path]) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io("create", dir, e))?;
    let d = canonical(dir);
    for i in inputs {
        let c = canonical(i);
        let name = c.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if c.parent() == Some(d.as_path()) && kingpin_report::html::writes(&name) {
            return Err(Error::invalid(format!(
                "refusing to write the report into {}: it would replace the input {} (give another --report folder)",
                dir.display(),
                i.display()
            )));
        }
    }
    check_writable(&dir.join("index.html"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("kingpin-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("dir");
        dir
    }

    #[test]
    fn atomic_writes_replace_the_file_and_leave_no_temporary() {
        let dir = std::env::temp_dir().join(format!("kingpin-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let f = dir.join("out.tir");
        write_atomic(&f, b"old").expect("write");
        write_atomic(&f, b"new").expect("write");
        assert_eq!(std::fs::read(&f).expect("read"), b"new");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .expect("list")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        // into a folder that does not exist: an error naming the temporary file's folder
        let e = write_atomic(&dir.join("missing/out.tir"), b"x").expect_err("no folder");
        assert!(e.to_string().contains("missing"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_streamed_file_appears_on_commit_and_not_on_an_error() {
        use std::io::Write as _;
        let dir = scratch("stream");
        let f = dir.join("out.csv");
        std::fs::write(&f, "old").expect("write");
        let mut w = AtomicFile::create(&f).expect("create");
        w.write_all(b"half").expect("write");
        drop(w); // an error on the way
        assert_eq!(std::fs::read(&f).expect("read"), b"old", "the old file stays");
        let mut w = AtomicFile::create(&f).expect("create");
        w.write_all(b"new").expect("write");
        w.commit().expect("commit");
        assert_eq!(std::fs::read(&f).expect("read"), b"new");
        assert_eq!(std::fs::read_dir(&dir).expect("list").count(), 1, "no temporary left");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_output_that_is_an_input_is_refused_whatever_its_spelling() {
        let dir = scratch("same");
        let input = dir.join("a.tir");
        std::fs::write(&input, "x").expect("write");
        let dotted = dir.join(".").join("a.tir");
        let up = dir.join("sub").join("..").join("a.tir");
        std::fs::create_dir_all(dir.join("sub")).expect("sub");
        for out in [&input, &dotted, &up] {
            let e = refuse_overwrite(&[out], &[&input]).expect_err("same file");
            assert!(
                e.to_string().contains("refusing to write") && e.to_string().contains("a.tir"),
                "{e}"
            );
        }
        #[cfg(unix)]
        {
            let link = dir.join("link.tir");
            std::os::unix::fs::symlink(&input, &link).expect("link");
            assert!(refuse_overwrite(&[&link], &[&input]).is_err(), "a link to the input");
        }
        assert!(refuse_overwrite(&[&dir.join("b.tir")], &[&input]).is_ok());
        assert!(
            refuse_overwrite(&[&dir.join("b.tir"), &dir.join("./b.tir")], &[&input]).is_err(),
            "two outputs"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_report_folder_holding_an_input_under_a_report_name_is_refused() {
        let dir = scratch("report");
        let input = dir.join("01-fy-vs-alpha.csv");
        let other = dir.join("data.csv");
        std::fs::write(&input, "x").expect("write");
        std::fs::write(&other, "x").expect("write");
        let e = check_folder(&dir, &[&other, &input]).expect_err("replaced");
        assert!(e.to_string().contains("would replace the input"), "{e}");
        assert!(check_folder(&dir.join("."), &[&input]).is_err(), "another spelling");
        assert!(check_folder(&dir, &[&other]).is_ok(), "a name no report writes");
        assert!(check_folder(&dir.join("sub"), &[&input]).is_ok(), "another folder");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn unwritable_outputs_fail_before_the_work() {
        let dir = scratch("unwritable");
        assert!(check_writable(&dir.join("out.tir")).is_ok());
        assert!(!dir.join(".out.tir.kingpin-tmp").exists(), "the probe is removed");
        let e = check_writable(&dir.join("missing/out.tir")).expect_err("no folder");
        assert!(e.to_string().contains("missing"), "{e}");
        let e = check_writable(&dir).expect_err("a folder");
        assert!(e.to_string().contains("is a folder"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
