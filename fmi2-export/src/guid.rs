//! The GUID of a variable table: XXH3-128 over a canonical encoding of everything
//! `modelDescription.xml` is rendered from, written field by field (no formatting machinery,
//! nothing that depends on how Rust prints a value). Every field of [`ModelInfo`], [`VarDef`],
//! [`Enumeration`] and [`EnumItem`] is taken apart exhaustively, so a field added to one of
//! them does not compile until it is hashed here too.

use crate::spec::{EnumItem, Enumeration, ModelInfo, VarDef};
use model_description::{Causality, Initial, Value, Variability};
use twox_hash::XxHash3_128;

/// Changes when the rendering of `modelDescription.xml` changes while the table does not.
const FORMAT: &str = "exo-cosim modelDescription 3";

/// The GUID of the model `info` with `variables`, as `{8-4-4-4-12}` hexadecimal digits.
pub fn of(info: &ModelInfo, variables: &[VarDef]) -> String {
    let mut f = Feed { hash: XxHash3_128::new(), buf: [0; FEED_BUFFER], len: 0 };
    f.str(FORMAT);
    f.info(info);
    f.usize(variables.len());
    for v in variables {
        f.var(v);
    }
    let h = f.finish();
    let (a, b) = ((h >> 64) as u64, h as u64);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (a >> 32) as u32,
        (a >> 16) as u16,
        a as u16,
        (b >> 48) as u16,
        b & 0xffff_ffff_ffff
    )
}

/// The bytes [`Feed`] gathers before it hands them to the hash in one call.
const FEED_BUFFER: usize = 4096;

/// The hash fed with length-prefixed fields, so that no two tables feed the same bytes. The
/// fields (mostly a few bytes each) are gathered in `buf` and hashed a buffer at a time: the
/// digest is that of the concatenated bytes whatever the chunks, and one call per field cost
/// more than the rest of the table's build.
struct Feed {
    hash: XxHash3_128,
    buf: [u8; FEED_BUFFER],
    len: usize,
}

impl Feed {
    #[inline]
    fn write(&mut self, b: &[u8]) {
        if self.len + b.len() > FEED_BUFFER {
            self.flush();
            if b.len() > FEED_BUFFER {
                self.hash.write(b);
                return;
            }
        }
        self.buf[self.len..self.len + b.len()].copy_from_slice(b);
        self.len += b.len();
    }
    fn flush(&mut self) {
        self.hash.write(&self.buf[..self.len]);
        self.len = 0;
    }
    fn finish(mut self) -> u128 {
        self.flush();
        self.hash.finish_128()
    }
    #[inline]
    fn bytes(&mut self, b: &[u8]) {
        self.write(&(b.len() as u64).to_le_bytes());
        self.write(b);
    }
    #[inline]
    fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
    #[inline]
    fn usize(&mut self, n: usize) {
        self.write(&(n as u64).to_le_bytes());
    }
    #[inline]
    fn f64(&mut self, x: f64) {
        self.write(&x.to_bits().to_le_bytes());
    }
    #[inline]
    fn tag(&mut self, t: u8) {
        self.write(&[t]);
    }
    fn opt_f64(&mut self, x: Option<f64>) {
        match x {
            None => self.tag(0),
            Some(x) => {
                self.tag(1);
                self.f64(x);
            }
        }
    }

    fn info(&mut self, i: &ModelInfo) {
        let ModelInfo {
            model_name,
            model_identifier,
            description,
            author,
            version,
            needs_resources,
            default_start,
            default_stop,
            default_step,
            documentation,
        } = i;
        for s in [model_name, model_identifier, description, author, version] {
            self.str(s);
        }
        self.tag(u8::from(*needs_resources));
        for x in [default_start, default_stop, default_step] {
            self.f64(*x);
        }
        self.usize(documentation.len());
        documentation.iter().for_each(|d| self.str(d));
    }

    fn var(&mut self, v: &VarDef) {
        let VarDef {
            name,
            vr,
            description,
            causality,
            variability,
            initial,
            start,
            unit,
            min,
            max,
            depends_on,
            enumeration,
            initial_depends_on_all,
        } = v;
        self.str(name);
        self.usize(*vr as usize);
        self.str(description);
        self.tag(causality_code(*causality));
        self.tag(variability_code(*variability));
        self.tag(initial.map_or(0, initial_code));
        self.value(start);
        match unit {
            None => self.tag(0),
            Some(u) => {
                self.tag(1);
                self.str(u);
            }
        }
        self.opt_f64(*min);
        self.opt_f64(*max);
        self.usize(depends_on.len());
        depends_on.iter().for_each(|d| self.usize(*d as usize));
        match enumeration {
            None => self.tag(0),
            Some(e) => {
                self.tag(1);
                self.enumeration(e);
            }
        }
        self.tag(u8::from(*initial_depends_on_all));
    }

    fn value(&mut self, v: &Value) {
        match v {
            Value::Real(x) => {
                self.tag(1);
                self.f64(*x);
            }
            Value::Integer(n) => {
                self.tag(2);
                self.write(&n.to_le_bytes());
            }
            Value::Boolean(b) => {
                self.tag(3);
                self.tag(u8::from(*b));
            }
            Value::String(s) => {
                self.tag(4);
                self.str(s);
            }
        }
    }

    fn enumeration(&mut self, e: &Enumeration) {
        let Enumeration { name, description, items } = e;
        self.str(name);
        self.str(description);
        self.usize(items.len());
        for EnumItem { name, value, description } in items.iter() {
            self.str(name);
            self.write(&value.to_le_bytes());
            self.str(description);
        }
    }
}

fn causality_code(c: Causality) -> u8 {
    match c {
        Causality::Parameter => 1,
        Causality::CalculatedParameter => 2,
        Causality::Input => 3,
        Causality::Output => 4,
        Causality::Local => 5,
        Causality::Independent => 6,
    }
}

fn variability_code(v: Variability) -> u8 {
    match v {
        Variability::Constant => 1,
        Variability::Fixed => 2,
        Variability::Tunable => 3,
        Variability::Discrete => 4,
        Variability::Continuous => 5,
    }
}

fn initial_code(i: Initial) -> u8 {
    match i {
        Initial::Exact => 1,
        Initial::Approx => 2,
        Initial::Calculated => 3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::SpecBuilder;

    fn info() -> ModelInfo {
        crate::spec::test_info("m")
    }

    fn table(edit: impl Fn(&mut SpecBuilder)) -> String {
        let mut b = SpecBuilder::new(info());
        b.parameter("k", Value::Real(1.0), "gain").unit("1").range(0.0, 2.0);
        b.output("y", Value::Real(0.0), "out");
        edit(&mut b);
        b.build().guid
    }

    #[test]
    fn the_buffered_feed_hashes_the_concatenated_bytes() {
        let long = vec![7u8; 3 * FEED_BUFFER + 5];
        let chunks: [&[u8]; 6] =
            [b"ab", &long[..FEED_BUFFER - 1], b"cde", &long, &[], &long[..FEED_BUFFER]];
        let mut f = Feed { hash: XxHash3_128::new(), buf: [0; FEED_BUFFER], len: 0 };
        chunks.iter().for_each(|c| f.write(c));
        assert_eq!(f.finish(), XxHash3_128::oneshot(&chunks.concat()));
    }

    #[test]
    fn the_guid_is_stable_and_changes_with_any_field() {
        let base = table(|_| {});
        assert_eq!(base, table(|_| {}), "same table, same GUID");
        assert_eq!(base.len(), 38);
        let changed = [
            table(|b| {
                b.input("u", Value::Real(0.0), "in");
            }),
            table(|b| {
                b.output("z", Value::Real(0.0), "out");
            }),
            table(|b| {
                b.output("z", Value::Real(0.0), "out").unit("m");
            }),
            table(|b| {
                b.output("z", Value::Integer(0), "out");
            }),
            table(|b| {
                b.parameter("z", Value::Real(0.0), "p").max(1.0);
            }),
            table(|b| {
                b.parameter("z", Value::Real(0.0), "p").min(-1.0);
            }),
        ];
        for (i, g) in changed.iter().enumerate() {
            assert_ne!(&base, g, "change {i}");
        }
        let mut other = info();
        other.default_step = 0.2;
        let mut b = SpecBuilder::new(other);
        b.parameter("k", Value::Real(1.0), "gain").unit("1").range(0.0, 2.0);
        b.output("y", Value::Real(0.0), "out");
        assert_ne!(base, b.build().guid, "the model information counts");
    }
}
