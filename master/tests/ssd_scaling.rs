//! Reading an SSD is linear in its size: a generated 10 MB `SystemStructure.ssd` with 1,000
//! components (connectors, inline parameter bindings, connections) parses in under 1 s, and
//! four times the document takes less than eight times as long (a quadratic reader takes 16×).
//!
//! The timing test needs optimised code: `scripts/test` runs it with
//! `cargo test --release -p cosim-master --test ssd_scaling -- --nocapture`; in a debug build
//! it is ignored and only the generator is checked.

use std::fmt::Write;
use std::path::Path;
use std::time::{Duration, Instant};

const CONNECTORS: usize = 20;
const PARAMETERS: usize = 90;
const CONNECTIONS: usize = 10;

/// An SSD with `n` components, each with `CONNECTORS` connectors, `PARAMETERS` inline
/// parameters, and `CONNECTIONS` connections from the previous component.
fn generate(n: usize) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"bench\">\n  <ssd:System name=\"root\">\n    <ssd:Elements>\n",
    );
    for c in 0..n {
        let _ = writeln!(s, "      <ssd:Component name=\"c{c}\" source=\"resources/m.fmu\">");
        s.push_str("        <ssd:Connectors>\n");
        for k in 0..CONNECTORS {
            let kind = if k % 2 == 0 { "input" } else { "output" };
            let _ = writeln!(
                s,
                "          <ssd:Connector name=\"v{k}\" kind=\"{kind}\"><ssc:Real unit=\"rad\"/></ssd:Connector>"
            );
        }
        s.push_str("        </ssd:Connectors>\n        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" name=\"p\">\n                <ssv:Parameters>\n");
        for k in 0..PARAMETERS {
            let _ = writeln!(
                s,
                "                  <ssv:Parameter name=\"p{k}\"><ssv:Real value=\"{}.25\"/></ssv:Parameter>",
                c + k
            );
        }
        s.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for c in 1..n {
        for k in 0..CONNECTIONS {
            let _ = writeln!(
                s,
                "      <ssd:Connection startElement=\"c{}\" startConnector=\"v{}\" endElement=\"c{c}\" endConnector=\"v{}\"><ssc:LinearTransformation factor=\"2\" offset=\"0.5\"/></ssd:Connection>",
                c - 1,
                2 * k + 1,
                2 * k
            );
        }
    }
    s.push_str("    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"1\"/>\n</ssd:SystemStructureDescription>\n");
    s
}

fn parse(text: &str) -> cosim_master::ssp::Scenario {
    cosim_master::ssp::parse_ssd(text, "bench.ssd", Path::new("/nonexistent")).unwrap()
}

/// The fastest of three parses.
fn best_of_three(text: &str) -> Duration {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            let s = parse(text);
            let d = t.elapsed();
            drop(s);
            d
        })
        .min()
        .unwrap()
}

#[test]
fn the_generated_ssd_reads_back_completely() {
    let s = parse(&generate(5));
    assert_eq!(s.components.len(), 5);
    assert!(s.components.iter().all(|c| c.connectors.len() == CONNECTORS));
    assert_eq!(s.parameters.len(), 5 * PARAMETERS);
    assert_eq!(s.connections.len(), 4 * CONNECTIONS);
    let last = s.connections.last().unwrap();
    assert_eq!((last.start_element.as_str(), last.end_connector.as_str()), ("c3", "v18"));
    assert_eq!(last.transform.map(|t| (t.factor, t.offset)), Some((2.0, 0.5)));
}

#[test]
#[cfg_attr(debug_assertions, ignore = "timing: run with --release (scripts/test does)")]
fn a_10_mb_ssd_with_1000_components_parses_in_under_a_second_and_linearly() {
    let big = generate(1000);
    let small = generate(250);
    assert!(big.len() >= 10_000_000, "{} bytes", big.len());
    let (t_small, t_big) = (best_of_three(&small), best_of_three(&big));
    let ratio = t_big.as_secs_f64() / t_small.as_secs_f64();
    println!(
        "SSD parse: {:.1} MB, 250 components: {:.1} ms; {:.1} MB, 1000 components: {:.1} ms; ratio {ratio:.2} for 4x the size",
        small.len() as f64 / 1e6,
        t_small.as_secs_f64() * 1e3,
        big.len() as f64 / 1e6,
        t_big.as_secs_f64() * 1e3
    );
    let t = Instant::now();
    let doc = xml_tree::Document::parse(&big, "bench.ssd", &xml_tree::Limits::default()).unwrap();
    println!("of which the XML document: {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    drop(doc);
    assert!(t_big < Duration::from_secs(1), "10 MB took {t_big:?}");
    assert!(ratio < 8.0, "4x the size took {ratio:.2}x the time: not linear");
}
