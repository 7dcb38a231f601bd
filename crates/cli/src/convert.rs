//! `spdeshape convert`.
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use spdeshape_io::{Format, WriteOptions};
use spdeshape_mesh::Policy;

use crate::args::{EncodingArg, FormatArg, ReadArgs, RepairArgs};

/// Options of `spdeshape convert`.
#[derive(Args)]
pub struct ConvertArgs {
    /// Input file.
    input: PathBuf,
    /// Output file (written atomically: a temporary file, then a rename).
    output: PathBuf,
    #[command(flatten)]
    read: ReadArgs,
    #[command(flatten)]
    repair: RepairArgs,
    /// Output format (default: from the output file name).
    #[arg(long, value_name = "FORMAT", value_enum)]
    to: Option<FormatArg>,
    /// Text or binary output, for formats that have both.
    #[arg(long, value_enum, default_value_t = EncodingArg(spdeshape_io::Encoding::default()))]
    encoding: EncodingArg,
}

pub fn run(a: ConvertArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let mut loaded = spdeshape_io::read(&a.input, &a.read.options(Policy::Report))?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let target = match a.to {
        Some(f) => f.0,
        None => Format::from_path(&a.output).with_context(|| {
            format!(
                "cannot tell the output format from \"{}\"; pass --to FORMAT",
                a.output.display()
            )
        })?,
    };
    let dropped = target.dropped_point_fields(&loaded.data);
    let wopts = WriteOptions {
        format: Some(target),
        encoding: a.encoding.into(),
    };
    spdeshape_io::write(&a.output, &loaded.data, &wopts)?;
    if !quiet {
        for n in &loaded.info.notes {
            eprintln!("note: {}: {n}", a.input.display());
        }
        if !dropped.is_empty() {
            let names: Vec<String> = dropped.iter().map(|n| format!("\"{n}\"")).collect();
            eprintln!(
                "warning: {} cannot hold the fields {}; they were not written",
                target.name(),
                names.join(", ")
            );
        }
    }
    repaired.write(&a.output, quiet)
}
