//! `dogfight fly`: one aircraft through a maneuver sequence.

use std::io::Write;

use clap::Args;
use serde_json::json;

use smcts_dogfight::aircraft::{AircraftState, Maneuver, fly};

use crate::error::{CliError, CliResult};
use crate::options::{AircraftOpts, parse_init};

/// Arguments of `dogfight fly`.
#[derive(Args, Debug)]
pub struct FlyArgs {
    /// Initial state X,Y,HEADING_DEG,BANK_DEG (m, m, deg clockwise from north, deg).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "X,Y,HEADING_DEG,BANK_DEG"
    )]
    pub init: String,
    /// Maneuver letters: L (left), H or S (hold), R (right), e.g. LLHRR.
    #[arg(long)]
    pub maneuvers: String,
    #[command(flatten)]
    pub aircraft: AircraftOpts,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

fn state_json(t: f64, s: &AircraftState) -> serde_json::Value {
    json!({"t": t, "x": s.x, "y": s.y, "heading": s.heading, "bank": s.bank})
}

/// Flies and writes each state as it is reached (a long sequence streams).
pub fn run(a: FlyArgs, out: &mut dyn Write) -> CliResult {
    let params = a.aircraft.params();
    params.validate()?;
    let init = parse_init("init", &a.init, &params)?;
    let maneuvers = Maneuver::parse_sequence(&a.maneuvers)?;
    let dt = params.maneuver_time();
    let mut s = init;
    if a.json {
        out.write_all(b"{\"states\":[").map_err(CliError::stdout)?;
        for k in 0..=maneuvers.len() {
            if k > 0 {
                s = fly(&s, maneuvers[k - 1], &params);
                out.write_all(b",").map_err(CliError::stdout)?;
            }
            serde_json::to_writer(&mut *out, &state_json(k as f64 * dt, &s))
                .map_err(|e| CliError::stdout(e.into()))?;
        }
        return writeln!(out, "]}}").map_err(CliError::stdout);
    }
    writeln!(
        out,
        "    t (s)        x (m)        y (m)  heading (deg)  bank (deg)  next"
    )
    .map_err(CliError::stdout)?;
    for k in 0..=maneuvers.len() {
        if k > 0 {
            s = fly(&s, maneuvers[k - 1], &params);
        }
        let next = maneuvers.get(k).map(|m| m.name()).unwrap_or("");
        let line = format!(
            "{:9.3} {:12.4} {:12.4} {:14.3} {:11.3}  {next}",
            k as f64 * dt,
            s.x,
            s.y,
            s.heading.to_degrees(),
            s.bank.to_degrees()
        );
        writeln!(out, "{}", line.trim_end()).map_err(CliError::stdout)?;
    }
    Ok(())
}
