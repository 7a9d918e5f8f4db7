//! `dogfight merge`: the shards of a study recombined exactly, in bounded memory.
//!
//! Shard files can hold millions of games, so they are never read whole: a first pass
//! reads each file's configuration and range (skipping its rows), checks the shards
//! belong together and cover the study, and a second pass streams the rows in game
//! order, each checked by the core's `study::ShardCheck`, into the counts (and the
//! CSV). Reading goes through [`Guarded`], which caps
//! every JSON token, so no input, not even `/dev/zero` or one giant string, can make
//! the reader buffer without bound.

use std::fmt;
use std::fs::File;
use std::io::{BufReader, Read, Write};
use std::path::{Path, PathBuf};

use clap::Args;
use serde::de::{self, DeserializeSeed, IgnoredAny, MapAccess, SeqAccess, Visitor};

use smcts_dogfight::Error;
use smcts_dogfight::study::{self, ShardCheck, ShardRow, StudyConfig, Tally};

use crate::error::{CliError, CliResult};
use crate::study::{CsvOut, report};

/// Arguments of `dogfight merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Partial results written by `dogfight study --shard K/N --out FILE`. Every row is
    /// checked: its start recomputed from the study's seed, its win time against its
    /// maneuvers, the rest (who won, when) by its checksum; files from a dogfight
    /// before row checksums are refused (run their shards again).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Write per-game results as CSV (removed again if the merge is refused).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the bars (.svg or .png).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Longest JSON token accepted in a shard file, bytes: far above any number or name a
/// study writes.
const MAX_TOKEN: usize = 1 << 16;

/// A reader that fails once a string or a bare token (number, literal) grows beyond
/// [`MAX_TOKEN`] bytes: the JSON parser buffers a token whole, so this bounds its memory.
struct Guarded<R> {
    inner: R,
    in_string: bool,
    escaped: bool,
    run: usize,
}

impl<R: Read> Guarded<R> {
    fn new(inner: R) -> Self {
        Guarded {
            inner,
            in_string: false,
            escaped: false,
            run: 0,
        }
    }
}

impl<R: Read> Read for Guarded<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        for &b in &buf[..n] {
            if self.in_string {
                if self.escaped {
                    self.escaped = false;
                } else if b == b'\\' {
                    self.escaped = true;
                } else if b == b'"' {
                    self.in_string = false;
                    self.run = 0;
                    continue;
                }
                self.run += 1;
            } else if b == b'"' {
                self.in_string = true;
                self.run = 0;
            } else if matches!(
                b,
                b'{' | b'}' | b'[' | b']' | b',' | b':' | b' ' | b'\n' | b'\r' | b'\t'
            ) {
                self.run = 0;
            } else {
                self.run += 1;
            }
            if self.run > MAX_TOKEN {
                return Err(std::io::Error::new(
                    std::io::ErrorKind::InvalidData,
                    format!("a JSON token longer than {MAX_TOKEN} bytes: not a shard file"),
                ));
            }
        }
        Ok(n)
    }
}

/// A shard file's head: what the first pass reads.
#[derive(serde::Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Head {
    version: u32,
    config: StudyConfig,
    range: [u32; 2],
    #[allow(dead_code)]
    results: IgnoredAny,
}

fn open(
    path: &Path,
) -> CliResult<serde_json::Deserializer<serde_json::de::IoRead<Guarded<BufReader<File>>>>> {
    let f = File::open(path).map_err(|e| CliError::io(path, e))?;
    Ok(serde_json::Deserializer::from_reader(Guarded::new(
        BufReader::new(f),
    )))
}

fn not_a_shard(path: &Path, e: impl fmt::Display) -> CliError {
    Error::Decode {
        path: path.display().to_string(),
        message: format!(
            "not a partial result written by `dogfight study --shard K/N --out FILE`: {e}"
        ),
    }
    .into()
}

/// The rows of one shard, fed to a callback as they are parsed (the second pass).
struct Rows<'a> {
    each: &'a mut dyn FnMut(ShardRow) -> Result<(), String>,
}

impl<'de> DeserializeSeed<'de> for Rows<'_> {
    type Value = ();
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for Rows<'_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an array of game results")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        while let Some(r) = seq.next_element::<ShardRow>()? {
            (self.each)(r).map_err(de::Error::custom)?;
        }
        Ok(())
    }
}

/// A whole shard file with its rows streamed to `each` (the other fields skipped: the
/// first pass checked them).
struct Streamed<'a>(Rows<'a>);

impl<'de> DeserializeSeed<'de> for Streamed<'_> {
    type Value = ();
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de> Visitor<'de> for Streamed<'_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a partial result")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let mut rows = Some(self.0);
        while let Some(key) = map.next_key::<String>()? {
            if key == "results"
                && let Some(r) = rows.take()
            {
                map.next_value_seed(r)?;
                continue;
            }
            map.next_value::<IgnoredAny>()?;
        }
        Ok(())
    }
}

/// `dogfight merge`.
pub fn run(a: MergeArgs, out: &mut dyn Write) -> CliResult {
    // Pass 1: heads, each configuration checked exactly as `study` checks its own.
    let mut heads = Vec::with_capacity(a.files.len());
    for path in &a.files {
        let mut de = open(path)?;
        let head: Head =
            serde::Deserialize::deserialize(&mut de).map_err(|e| not_a_shard(path, e))?;
        de.end().map_err(|e| not_a_shard(path, e))?;
        study::check_version(head.version).map_err(|e| Error::Decode {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        head.config
            .validate()
            .map_err(|e| CliError::Core(e.within(&format!("{}: config", path.display()))))?;
        heads.push((path, head));
    }
    let first = heads[0].1.config.clone();
    for (path, h) in &heads {
        if h.config != first {
            return Err(Error::Inconsistent {
                field: format!("merge: {}", path.display()),
                rule: "is a shard of a different study (its configuration differs from the first file's)".into(),
            }
            .into());
        }
        let [from, to] = h.range;
        if from > to || to > first.games {
            return Err(Error::Inconsistent {
                field: format!("merge: {}", path.display()),
                rule: format!(
                    "its range [{from}, {to}) is not within the study's {} games",
                    first.games
                ),
            }
            .into());
        }
    }
    heads.sort_by_key(|(_, h)| h.range[0]);
    let mut next = 0u32;
    for (path, h) in &heads {
        if h.range[0] != next {
            return Err(Error::Inconsistent {
                field: "merge".into(),
                rule: if h.range[0] < next {
                    format!("shards overlap at game {} ({})", h.range[0], path.display())
                } else {
                    format!("games [{next}, {}) are missing", h.range[0])
                },
            }
            .into());
        }
        next = h.range[1];
    }
    if next != first.games {
        return Err(Error::Inconsistent {
            field: "merge".into(),
            rule: format!("games [{next}, {}) are missing", first.games),
        }
        .into());
    }
    if let Some(p) = &a.plot {
        smcts_dogfight::plot::check_target(p).map_err(CliError::Plot)?;
    }
    let cfg = first;
    let mut csv = a.csv.as_deref().map(CsvOut::create).transpose()?;
    let tally = match count_rows(&cfg, &heads, csv.as_mut()) {
        Ok(t) => t,
        Err(e) => {
            // No CSV of a merge that was refused: its rows stop at the bad one.
            drop(csv);
            if let Some(p) = &a.csv {
                let _ = std::fs::remove_file(p);
            }
            return Err(e);
        }
    };
    if let Some(c) = csv {
        c.finish()?;
    }
    report(
        &cfg,
        &tally.summary(),
        None,
        &a.plot,
        a.json,
        "Merged study",
        None,
        out,
    )
}

/// Pass 2: the rows of every shard in game order, each checked against the study
/// ([`ShardCheck::verify`]), counted and written to the CSV.
fn count_rows(
    cfg: &StudyConfig,
    heads: &[(&PathBuf, Head)],
    mut csv: Option<&mut CsvOut>,
) -> CliResult<Tally> {
    let check = ShardCheck::new(cfg)?;
    let mut tally = Tally::default();
    for (path, h) in heads {
        let [from, to] = h.range;
        let mut expect = from;
        // What stopped the rows, told as itself rather than as a parse error.
        let mut stopped: Option<CliError> = None;
        let mut each = |row: ShardRow| -> Result<(), String> {
            let r = &row.result;
            if r.index != expect || r.index >= to {
                return Err(format!(
                    "its results do not match its range [{from}, {to}): game {} where {expect} was due",
                    r.index
                ));
            }
            if let Err(e) = check.verify(&row) {
                let text = e.to_string();
                stopped = Some(CliError::Core(Error::Decode {
                    path: path.display().to_string(),
                    message: text.clone(),
                }));
                return Err(text);
            }
            expect += 1;
            tally.add(r);
            if let Some(c) = csv.as_deref_mut()
                && let Err(e) = c.row(r)
            {
                let text = e.to_string();
                stopped = Some(e);
                return Err(text);
            }
            Ok(())
        };
        let mut de = open(path)?;
        let streamed = Streamed(Rows { each: &mut each }).deserialize(&mut de);
        if let Some(e) = stopped {
            return Err(e);
        }
        streamed.map_err(|e| not_a_shard(path, e))?;
        if expect != to {
            return Err(Error::Inconsistent {
                field: format!("merge: {}", path.display()),
                rule: format!(
                    "its results do not match its range [{from}, {to}): {} rows",
                    expect - from
                ),
            }
            .into());
        }
    }
    Ok(tally)
}
