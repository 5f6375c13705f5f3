//! `steinitz graph info`: connectivity, planarity, SPQR tree, canonical form.

use anyhow::Result;
use clap::Subcommand;
use std::path::PathBuf;
use std::process::ExitCode;

/// Graph commands.
#[derive(Subcommand)]
pub enum GraphCommand {
    /// Reports each graph of a file (edge list, plantri ASCII or graph6).
    Info {
        /// The graph file.
        file: PathBuf,
        /// One JSON object per graph per line.
        #[arg(long)]
        json: bool,
    },
}

/// Runs a graph command.
pub fn run(cmd: GraphCommand) -> Result<ExitCode> {
    match cmd {
        GraphCommand::Info { file, json } => {
            let records = steinitz_graph::formats::read_graphs(&file)?;
            for (i, r) in records.iter().enumerate() {
                let rep = steinitz_graph::report::report(&r.graph);
                if json {
                    let mut v = serde_json::to_value(&rep)?;
                    v["line"] = serde_json::json!(r.line);
                    println!("{}", serde_json::to_string(&v)?);
                } else {
                    if records.len() > 1 {
                        println!("graph {} (line {}):", i + 1, r.line);
                    }
                    println!("{rep}");
                }
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
