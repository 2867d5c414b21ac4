//! The `master` command line: inspect (`info`), simulate and validate FMI 2.0 Co-Simulation
//! FMUs and SSP systems, and run the paper's experiments (`experiment`, `sweep`).

use crate::experiment::command::{ExperimentCommand, JOB_OPTIONS};
use crate::experiment::sweep::SweepCommand;
use crate::run_args::RunArgs;
use clap::{Parser, Subcommand};
use master::{
    CsvWriter, Fmu, NoRecorder, RecordSelection, Recorder, RunEnd, SimulateOptions, Simulation,
    Value,
};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// `writeln!` into a String (cannot fail).
macro_rules! w {
    ($out:expr, $($arg:tt)*) => {
        let _ = writeln!($out, $($arg)*);
    };
}

#[derive(Parser)]
#[command(
    name = "master",
    version,
    about = "FMI 2.0 Co-Simulation master (FMUs and SSP systems)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the model description of an FMU.
    Info {
        /// The .fmu file (or an unpacked FMU folder).
        file: PathBuf,
    },
    /// Simulate an FMU or an SSP system (.ssp archive or .ssd next to its FMUs).
    Simulate(SimArgs),
    /// Check an FMU (model description and binary) or an SSP system: one line per problem,
    /// exit status 0 when there is none.
    Validate {
        /// FILE.fmu (or an unpacked FMU folder), FILE.ssp or FILE.ssd.
        file: PathBuf,
        /// Shared library to load with RTLD_GLOBAL first (e.g. libpython3.11.so for pythonfmu FMUs).
        #[arg(long)]
        preload: Vec<PathBuf>,
    },
    /// Reproduce the paper's experiments (wheeled robot, hand).
    #[command(subcommand)]
    Experiment(crate::experiment::ExperimentCommand),
    /// Run an experiment over a grid of settings (`--vary COMP.VAR=V1,V2,...`), same seeds at every point.
    #[command(subcommand)]
    Sweep(crate::experiment::sweep::SweepCommand),
    /// Write the signal viewer page of result CSVs (several: overlaid), to open in a browser.
    Report {
        /// Result CSVs (`time` first), e.g. of `master simulate`.
        #[arg(required = true)]
        csv: Vec<PathBuf>,
        /// The page to write.
        #[arg(long, short, value_name = "FILE.html")]
        output: PathBuf,
    },
}

#[derive(clap::Args)]
struct SimArgs {
    /// FILE.fmu, FILE.ssp or FILE.ssd.
    file: PathBuf,
    #[command(flatten)]
    run: RunArgs,
    /// Result CSV file (default: <model or system name>_out.csv in the current folder).
    #[arg(long, short)]
    output: Option<PathBuf>,
    /// Shared library to load with RTLD_GLOBAL before the FMUs (e.g. libpython3.11.so).
    #[arg(long)]
    preload: Vec<PathBuf>,
    /// Also write the signal viewer page of the result CSV (as `master report`).
    #[arg(long, value_name = "FILE.html")]
    report: Option<PathBuf>,
}

fn fmt_value(v: &Value) -> String {
    match v {
        Value::Real(x) => format!("{x}"),
        Value::Integer(x) => format!("{x}"),
        Value::Boolean(x) => format!("{x}"),
        Value::String(s) => format!("\"{s}\""),
    }
}

fn info(file: &Path) -> master::Result<()> {
    use std::fmt::Write as _;
    let mut out = String::new();
    let fmu = Fmu::load(file)?;
    let md = &fmu.md;
    let cs = &md.co_simulation;
    w!(out, "Model:            {}", md.model_name);
    if !md.description.is_empty() {
        w!(out, "Description:      {}", md.description);
    }
    w!(out, "FMI version:      {}", md.fmi_version);
    let kinds: Vec<String> = [
        md.has_co_simulation
            .then(|| format!("Co-Simulation (modelIdentifier {})", cs.model_identifier)),
        md.model_exchange.as_ref().map(|me| {
            format!(
                "Model Exchange (modelIdentifier {}, {} states, {} event indicators)",
                me.model_identifier,
                md.derivatives.len(),
                md.number_of_event_indicators
            )
        }),
    ]
    .into_iter()
    .flatten()
    .collect();
    w!(out, "FMI type:         {}", kinds.join("; "));
    w!(out, "GUID:             {}", md.guid);
    if !md.generation_tool.is_empty() {
        w!(out, "Generation tool:  {}", md.generation_tool);
    }
    let d = md.default_experiment;
    let o = |x: Option<f64>| x.map(|x| x.to_string()).unwrap_or_else(|| "-".into());
    w!(
        out,
        "Default experiment: start {}, stop {}, step {}, tolerance {}",
        o(d.start_time),
        o(d.stop_time),
        o(d.step_size),
        o(d.tolerance)
    );
    w!(
        out,
        "Capabilities:     variable step {}, get/set state {}, serialize state {}",
        cs.can_handle_variable_communication_step_size,
        cs.can_get_and_set_fmu_state,
        cs.can_serialize_fmu_state
    );
    w!(out, "Variables ({}):", md.variables.len());
    w!(
        out,
        "  {:<28} {:>5} {:<8} {:<20} {:<11} {:<14} description",
        "name",
        "vr",
        "type",
        "causality",
        "variability",
        "start"
    );
    for v in &md.variables {
        let start = v.start.as_ref().map(fmt_value).unwrap_or_default();
        let unit = v
            .unit
            .as_ref()
            .map(|u| format!(" [{u}]"))
            .unwrap_or_default();
        w!(
            out,
            "  {:<28} {:>5} {:<8} {:<20} {:<11} {:<14} {}{}",
            v.name,
            // FMI 3.0: the FMU's value reference and exact type, the structural causality.
            v.fmi3.as_ref().map_or(v.value_reference, |e| e.vr),
            match &v.fmi3 {
                Some(e) => e.ty.xml_name(),
                None if v.is_enumeration => "Enum",
                None => v.ty.name(),
            },
            if v.fmi3.as_ref().is_some_and(|e| e.structural) {
                "structuralParameter"
            } else {
                v.causality.name()
            },
            v.variability.name(),
            start,
            v.description,
            unit
        );
    }
    // FMI 3.0 section 2.4.7.1: these sizes are the structural parameters' start values; a
    // start value of the parameter resizes the array in that run.
    for (array, params) in md.fmi3.iter().flat_map(|f| &f.sized_by) {
        let len = md
            .variables
            .iter()
            .filter(|v| v.name.starts_with(&format!("{array}[")))
            .count();
        w!(
            out,
            "Array {array}: {len} elements from the structural parameter {} (its start value; \
             a start value of {} resizes it)",
            params.join(", "),
            params.join(", ")
        );
    }
    // Written at once, and a closed pipe (`master info X | head`) is not an error.
    match std::io::Write::write_all(&mut std::io::stdout().lock(), out.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(master::Error::io("<stdout>", e))
        }
        _ => Ok(()),
    }
}

fn simulate(a: &SimArgs) -> master::Result<()> {
    for lib in &a.preload {
        master::preload_library(lib)?;
    }
    if let Some(t) = a.run.timeout {
        crate::signals::start_timeout(std::time::Duration::from_secs_f64(t));
    }
    let opts = SimulateOptions {
        stop: Some(crate::signals::token().clone()),
        ..a.run.options().map_err(master::Error::from)?
    };
    let mut sim = Simulation::prepare(&a.file, &opts)?;
    let output = a
        .output
        .clone()
        .unwrap_or_else(|| master::default_output(&a.file, &sim.name));
    // `--record none` writes no file at all: the run is for its side effects or timing.
    let record_nothing = matches!(a.run.record, Some(RecordSelection::None));
    if record_nothing && a.report.is_some() {
        return Err(master::Error::system(
            "--report draws the result CSV, and --record none writes none",
        ));
    }
    let mut out: Box<dyn Recorder> = if record_nothing {
        Box::new(NoRecorder)
    } else {
        Box::new(CsvWriter::create(&output)?)
    };
    let where_to = if record_nothing {
        "nothing recorded (--record none)".to_string()
    } else {
        format!("results in {}", output.display())
    };
    let (t0, t1) = (sim.system.time(), sim.system.stop_time());
    let show_bar = !a.run.quiet && std::io::stderr().is_terminal();
    let started = std::time::Instant::now();
    let mut bar: Option<indicatif::ProgressBar> = None;
    let mut progress = |t: f64| {
        // Only long runs get a bar: after a second of wall time.
        if !show_bar || started.elapsed().as_secs_f64() < 1.0 {
            return;
        }
        let b = bar.get_or_insert_with(|| {
            let b = indicatif::ProgressBar::new(1000);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {percent:>3}% t = {msg} [{elapsed} < {eta}]",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            b
        });
        let frac = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
        b.set_position((frac.clamp(0.0, 1.0) * 1000.0) as u64);
        b.set_message(format!("{t:.3}"));
    };
    let r = sim.run(out.as_mut(), Some(&mut progress));
    if let Some(b) = bar.take() {
        b.finish_and_clear();
    }
    // The CSV is complete once its writer is gone; the page is made from the file.
    drop(out);
    if let Some(page) = &a.report {
        crate::pages::report_csvs(std::slice::from_ref(&output), page)?;
    }
    match r? {
        RunEnd::Terminated(e) => {
            // An FMU ended the run (FMI 2.0, 4.2.3): a normal end, one line.
            if !a.run.quiet {
                eprintln!("{}: {e}; {where_to}", a.file.display());
            }
        }
        RunEnd::Completed => {
            if !a.run.quiet {
                // Three significant digits also for runs shorter than a millisecond.
                let secs = started.elapsed().as_secs_f64();
                let digits = (2.0 - secs.log10().floor()).clamp(3.0, 7.0) as usize;
                eprintln!(
                    "simulated {} from {t0} to {} in {} steps ({secs:.digits$} s); {where_to}",
                    a.file.display(),
                    sim.system.time(),
                    sim.system.steps(),
                );
            }
        }
    }
    Ok(())
}

/// Parses the process's command line, runs the command and returns its exit status.
pub fn main() -> ExitCode {
    ExitCode::from(run(std::env::args_os()))
}

/// The arguments after the command (`experiment`, `sweep`) without the options a trial job
/// sets itself (`JOB_OPTIONS`) and their values: which options take a value is clap's
/// description of the subcommand, so a runner needs no list of its own.
fn job_args(argv: &[std::ffi::OsString]) -> Vec<String> {
    use clap::CommandFactory;
    let args: Vec<String> = argv
        .iter()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let root = Cli::command();
    let Some(top) = args.first().and_then(|c| root.find_subcommand(c)) else {
        return Vec::new();
    };
    let sub = args.get(1).and_then(|c| top.find_subcommand(c));
    let takes_value = |name: &str| {
        sub.into_iter()
            .flat_map(|s| s.get_arguments())
            .find(|a| a.get_long() == Some(name))
            .is_some_and(|a| a.get_action().takes_values())
    };
    let mut out = Vec::new();
    let mut rest = args.iter().skip(1);
    while let Some(a) = rest.next() {
        let name = a
            .strip_prefix("--")
            .map(|n| n.split_once('=').map_or(n, |(n, _)| n));
        match name {
            Some(n) if JOB_OPTIONS.contains(&n) => {
                if !a.contains('=') && takes_value(n) {
                    rest.next();
                }
            }
            _ => out.push(a.clone()),
        }
    }
    out
}

/// Parses `args` (the first is the program's name), runs the command and returns its exit status
/// (the `gos-master` console script of the Python package calls this).
pub fn run<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let argv: Vec<std::ffi::OsString> = args.into_iter().map(Into::into).collect();
    let mut cli = Cli::parse_from(argv.clone());
    let job_args = job_args(&argv);
    match &mut cli.command {
        Command::Experiment(ExperimentCommand::Wheeled(a)) => a.common.job_args = job_args,
        Command::Experiment(ExperimentCommand::Hand(a)) => a.common.job_args = job_args,
        Command::Sweep(SweepCommand::Wheeled(a)) => a.exp.common.job_args = job_args,
        Command::Sweep(SweepCommand::Hand(a)) => a.exp.common.job_args = job_args,
        _ => {}
    }
    crate::logging::install();
    crate::signals::install();
    let r = match &cli.command {
        Command::Info { file } => info(file),
        Command::Simulate(a) => simulate(a),
        Command::Validate { file, preload } => {
            for lib in preload {
                if let Err(e) = master::preload_library(lib) {
                    eprintln!("error: {e}");
                    return 1;
                }
            }
            let found = master::validate::validate(file);
            for w in &found.warnings {
                println!("{}: warning: {w}", file.display());
            }
            let problems = found.problems;
            for p in &problems {
                println!("{}: {p}", file.display());
            }
            if problems.is_empty() {
                eprintln!("{}: no problems found", file.display());
                return 0;
            }
            eprintln!("{}: {} problem(s)", file.display(), problems.len());
            return 1;
        }
        Command::Experiment(c) => crate::experiment::command(c),
        Command::Sweep(c) => crate::experiment::sweep::command(c),
        Command::Report { csv, output } => crate::pages::report_csvs(csv, output),
    };
    match r {
        Ok(()) => 0,
        Err(e) => {
            let msg = e.to_string().replace('\n', " ");
            if crate::signals::timed_out() {
                eprintln!("error: --timeout: stopped, {msg}");
                return crate::signals::EXIT_TIMEOUT;
            }
            eprintln!("error: {msg}");
            if matches!(e, master::Error::Interrupted { .. }) || crate::signals::interrupted() {
                crate::signals::EXIT_INTERRUPTED
            } else {
                1
            }
        }
    }
}
