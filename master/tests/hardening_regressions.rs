//! Regression tests for master bugs found by fuzzing (tests/fuzz), fixed in
//! master/src/xmltree.rs: quadratic line counting (fuzzed inputs hung the parser) and deep
//! nesting (a stack overflow aborted the process).

mod common;
use std::path::Path;
use std::time::Instant;

/// A model description with `n` Real outputs (the size of a large industrial FMU's XML).
fn big_md(n: usize) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"Big\" guid=\"{x}\">\n<CoSimulation modelIdentifier=\"Big\"/>\n<ModelVariables>\n",
    );
    for i in 0..n {
        s += &format!(
            "<ScalarVariable name=\"v{i}\" valueReference=\"{i}\" causality=\"output\" variability=\"continuous\">\n<Real/>\n</ScalarVariable>\n"
        );
    }
    s += "</ModelVariables>\n<ModelStructure><Outputs>\n";
    for i in 0..n {
        s += &format!("<Unknown index=\"{}\"/>\n", i + 1);
    }
    s += "</Outputs></ModelStructure>\n</fmiModelDescription>\n";
    s
}

/// Bug 1: `xmltree::parse` computes every element's line number by counting newlines from the
/// start of the text (`line_of`), so parsing is quadratic: 2,000 variables 0.5 s, 4,000 2.1 s,
/// 8,000 8 s, 16,000 (2.3 MB) 34 s. Fix: advance the line count incrementally from the
/// previous position. Linear parsing of 16,000 variables takes well under a second; the bound
/// below only guards against the hang coming back (it is no speed target).
#[test]
fn parsing_a_large_model_description_is_linear() {
    let s = big_md(16_000);
    let t = Instant::now();
    let md = master::import::model_description::ModelDescription::parse(&s, Path::new("big.xml"))
        .unwrap();
    let dt = t.elapsed().as_secs_f64();
    assert_eq!(md.variables.len(), 16_000);
    assert!(dt < 10.0, "16,000 variables took {dt:.1} s");
}

/// The line an inner test prints when its body ran to the end.
const CHILD_DONE: &str = "HARDENING CHILD DONE";

/// Re-runs this test binary on one (inner) test and reports whether it exited normally after
/// running its body (a renamed `--exact` target runs no test and exits 0 too).
fn child_ok(test: &str) -> (bool, String) {
    let out = common::child::output(
        std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                test,
                "--ignored",
                "--nocapture",
                "--test-threads=1",
            ])
            .env("GOS_HARDENING_CHILD", "1"),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    let marker = format!("{CHILD_DONE} {test}");
    (
        out.status.success() && stderr.contains(&marker),
        format!(
            "{:?}, marker '{marker}' {}: {stderr}",
            out.status,
            if stderr.contains(&marker) {
                "printed"
            } else {
                "missing"
            }
        ),
    )
}

/// Bug 2: deeply nested XML overflows the stack (SIGABRT, "thread has overflowed its stack"):
/// the tree is dropped (and cloned, printed) recursively. `"<a>"*50000 + "</a>"*50000` kills a
/// test thread (2 MB stack); 300,000 levels kill the main thread. Fix: refuse nesting deeper
/// than a limit (e.g. 256 levels) with an Error::Xml naming the line.
#[test]
fn deeply_nested_xml_is_an_error_not_a_stack_overflow() {
    let (ok, log) = child_ok("deep_nesting_inner");
    assert!(ok, "parsing deeply nested XML killed the process: {log}");
}

#[test]
#[ignore = "run by deeply_nested_xml_is_an_error_not_a_stack_overflow in a child process"]
fn deep_nesting_inner() {
    if std::env::var_os("GOS_HARDENING_CHILD").is_none() {
        return;
    }
    let d = 100_000;
    let s = format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"D\" guid=\"g\"><ModelVariables>{}{}</ModelVariables></fmiModelDescription>",
        "<a>".repeat(d),
        "</a>".repeat(d)
    );
    let r = master::import::model_description::ModelDescription::parse(&s, Path::new("deep.xml"));
    assert!(r.is_err(), "100,000 nesting levels accepted");
    let r = master::ssp::Ssd::parse(&s, Path::new("deep.ssd"), Path::new("."));
    assert!(r.is_err());
    eprintln!("{CHILD_DONE} deep_nesting_inner");
}
