//! What a built variable table holds on the heap (issue 25): one block per name, one per
//! description that fills a placeholder, and the table itself. A description without a
//! placeholder and every unit are the declaration's own static text, not copies: the human
//! FMU builds a table of over a thousand variables at every instantiation.

use std::borrow::Cow;

mod common;

use fmi2_export::testing::{held, CountingAlloc};
use fmi2_export::{ModelSpec, SpecBuilder};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

const KEYS: [&str; 8] = ["a", "b", "c", "d", "e", "f", "g", "h"];

fmi2_export::declare! {
    /// Two families: one with a shared description, one whose description names its key.
    #[derive(Clone, Debug, PartialEq)]
    pub struct Table => TableVrs {
        /// Same text for every member.
        pub gain: [f64; 8] = parameter {
            per: KEYS, unit: "1", range: (0.0, 10.0),
            description: "a gain, the same text for every member",
        },
        /// Text per member.
        pub force: [f64; 8] = output { per: KEYS, unit: "N", description: "{0}: force" },
    }
}

/// The blocks a table holds: built with `declare`, measured against the same model without
/// variables.
fn blocks_held(declare: impl Fn(&mut SpecBuilder)) -> (i64, ModelSpec) {
    let before = held().0;
    let mut b = SpecBuilder::new(common::info("m"));
    declare(&mut b);
    let spec = b.build();
    (held().0 - before, spec)
}

#[test]
fn a_table_holds_one_block_per_name_and_per_filled_description() {
    let (empty, _) = blocks_held(|_| {});
    let (blocks, spec) = blocks_held(|b| {
        Table::declare_all(b);
    });
    assert_eq!(spec.variables.len(), 16);
    let (names, filled, table) = (16, 8, 1);
    assert_eq!(blocks - empty, names + filled + table, "blocks held beyond an empty table");
    let gain = spec.by_name("gain_c").expect("gain_c");
    assert!(matches!(gain.description, Cow::Borrowed("a gain, the same text for every member")));
    assert!(matches!(gain.unit, Some(Cow::Borrowed("1"))));
    let force = spec.by_name("force_h").expect("force_h");
    assert_eq!((force.description.as_ref(), force.unit.as_deref()), ("h: force", Some("N")));
}
