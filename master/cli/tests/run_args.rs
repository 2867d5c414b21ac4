//! One options type for every host: the command line and the Python package's JSON fill the
//! same `RunArgs`, and give the engine the same options.

use clap::Parser;
use master_cli::run_args::{OptionsError, RunArgs};

#[derive(Parser)]
struct Cli {
    #[command(flatten)]
    run: RunArgs,
}

fn from_cli(args: &[&str]) -> RunArgs {
    Cli::try_parse_from(std::iter::once("master").chain(args.iter().copied()))
        .unwrap_or_else(|e| panic!("{args:?}: {e}"))
        .run
}

#[test]
fn the_command_line_and_json_give_the_same_options() {
    let cli = from_cli(&[
        "--start-time",
        "0.5",
        "--stop-time",
        "10",
        "--step-size",
        "0.1",
        "--output-interval",
        "0.2",
        "--start-value",
        "a.k=3",
        "--start-value",
        "b.x=0.30000000000000004",
        "--record",
        "a.y,b.z",
        "--algorithm",
        "gauss-seidel",
        "--order",
        "b,a",
        "--relative-tolerance",
        "1e-6",
        "--interface-type",
        "ModelExchange",
        "--solver",
        "euler",
        "--replace",
        "a=/x/Other.fmu",
        "--unpack-limit",
        "2G",
        "--isolate",
        "a",
        "--isolate-memory",
        "512M",
        "--isolate-spin-us",
        "7",
        "--isolate-exe",
        "/usr/bin/master",
        "--timeout",
        "30",
        "-v",
    ]);
    // What `gos_fmi._run._options` writes for the same run (Python's names where fmpy's differ).
    let json = r#"{"start_time": 0.5, "stop_time": 10.0, "step_size": 0.1, "output_interval": 0.2,
        "start_values": ["a.k=3", "b.x=0.30000000000000004"], "input": null,
        "record": ["a.y", "b.z"], "algorithm": "gauss-seidel", "order": ["b", "a"],
        "relative_tolerance": 1e-06, "fmi_type": "ModelExchange", "solver": "Euler", "record_events": true,
        "replace": ["a=/x/Other.fmu"], "quiet": false, "verbose": true, "unpack_limit": 2147483648, "timeout": 30.0,
        "isolate": {"isolate": "a", "isolate_memory": 536870912, "isolate_exe": "/usr/bin/master",
                    "isolate_spin_us": 7}}"#;
    let py = RunArgs::from_json(json).unwrap();
    assert_eq!((cli.timeout, py.timeout), (Some(30.0), Some(30.0)));
    let (a, b) = (cli.options().unwrap(), py.options().unwrap());
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
    assert_eq!(a.step_size, Some(0.1));
    assert_eq!(a.tolerance, Some(1e-6));
    assert_eq!(a.load.unpack_limit, 2 << 30);
    assert_eq!(a.isolate.memory_limit, Some(512 << 20));
    assert_eq!(a.log_level, master::LogLevel::Verbose);
    assert!(matches!(&a.record, Some(master::RecordSelection::Names(n)) if n == &["a.y", "b.z"]));
}

#[test]
fn an_unknown_or_wrong_option_is_an_invalid_option_naming_it() {
    let unknown = RunArgs::from_json(r#"{"stop_tme": 1.0}"#).unwrap_err();
    assert!(
        matches!(&unknown, OptionsError::Invalid(m) if m.contains("stop_tme")),
        "{unknown}"
    );
    for (json, named) in [
        (r#"{"step_size": -0.1}"#, "step_size"),
        (r#"{"output_interval": 0.0}"#, "output_interval"),
        (r#"{"relative_tolerance": -1.0}"#, "relative_tolerance"),
        (r#"{"timeout": 0.0}"#, "timeout"),
        (r#"{"fmi_type": "Both"}"#, "fmi_type"),
        (r#"{"solver": "rk4"}"#, "solver"),
        (r#"{"algorithm": "random"}"#, "algorithm"),
        (r#"{"replace": ["noequals"]}"#, "COMPONENT=FILE.fmu"),
        (r#"{"isolate": {"isolat": "all"}}"#, "isolat"),
    ] {
        let e = RunArgs::from_json(json)
            .and_then(|a| a.options())
            .unwrap_err();
        assert!(
            matches!(&e, OptionsError::Invalid(m) if m.contains(named)),
            "{json}: {e}"
        );
    }
    // On the command line the number rules are clap's usage errors.
    for bad in ["--step-size=0", "--tolerance=-1", "--output-interval=nan"] {
        let e = Cli::try_parse_from(["master", bad]).err();
        assert!(
            e.is_some_and(|e| e.to_string().contains("not a positive number")),
            "{bad:?}"
        );
    }
}

#[test]
fn an_input_that_cannot_be_read_is_the_masters_error_naming_the_file() {
    let e = from_cli(&["--input", "/no/such/input.csv"])
        .options()
        .unwrap_err();
    assert!(
        matches!(&e, OptionsError::Master(_)) && e.to_string().contains("/no/such/input.csv"),
        "{e}"
    );
}
