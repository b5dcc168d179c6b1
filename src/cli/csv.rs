//! Minimal CSV and aligned-table writing for the commands' numeric output.

use std::fmt::Write as _;
use std::path::Path;

/// A table of numbers with named columns.
pub struct NumericTable {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl NumericTable {
    /// An empty table with the given column names.
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        NumericTable {
            header: header.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row (one value per column).
    pub fn push(&mut self, row: Vec<f64>) {
        debug_assert_eq!(row.len(), self.header.len());
        self.rows.push(row);
    }

    /// The table as CSV text; values in shortest round-trip form.
    pub fn to_csv(&self) -> String {
        let mut text = self.header.join(",");
        text.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        text
    }

    /// The table as CSV text with `decimals` digits after the point.
    pub fn to_csv_fixed(&self, decimals: usize) -> String {
        let mut text = self.header.join(",");
        text.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row.iter().map(|v| format!("{v:.decimals$}")).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        text
    }

    /// The table with aligned columns for a person, `decimals` digits after the point.
    pub fn to_aligned(&self, decimals: usize) -> String {
        let cells: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|row| row.iter().map(|v| format!("{v:.decimals$}")).collect())
            .collect();
        let widths: Vec<usize> = (0..self.header.len())
            .map(|c| {
                cells
                    .iter()
                    .map(|r| r[c].len())
                    .chain([self.header[c].len()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut text = String::new();
        for (c, h) in self.header.iter().enumerate() {
            let _ = write!(text, "{:>w$}  ", h, w = widths[c]);
        }
        text.push('\n');
        for row in &cells {
            for (c, v) in row.iter().enumerate() {
                let _ = write!(text, "{:>w$}  ", v, w = widths[c]);
            }
            text.push('\n');
        }
        text
    }

    /// Writes the CSV text to `path`.
    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        std::fs::write(path, self.to_csv())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

/// A CSV file written row by row (the same text as [`NumericTable::to_csv`]), so that a long
/// run's memory does not grow with its length.
pub struct CsvWriter {
    path: std::path::PathBuf,
    out: std::io::BufWriter<std::fs::File>,
    columns: usize,
}

impl CsvWriter {
    /// Creates `path` and writes the header line.
    pub fn create<S: AsRef<str>>(path: &Path, header: &[S]) -> Result<Self, String> {
        let file = std::fs::File::create(path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let mut writer = CsvWriter {
            path: path.to_path_buf(),
            out: std::io::BufWriter::new(file),
            columns: header.len(),
        };
        let names: Vec<&str> = header.iter().map(AsRef::as_ref).collect();
        writer.line(&names.join(","))?;
        Ok(writer)
    }

    fn line(&mut self, text: &str) -> Result<(), String> {
        use std::io::Write as _;
        writeln!(self.out, "{text}")
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))
    }

    /// Appends a row (one value per column), values in shortest round-trip form.
    pub fn push(&mut self, row: &[f64]) -> Result<(), String> {
        debug_assert_eq!(row.len(), self.columns);
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        self.line(&cells.join(","))
    }

    /// Flushes the file.
    pub fn finish(mut self) -> Result<(), String> {
        use std::io::Write as _;
        self.out
            .flush()
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))
    }
}
