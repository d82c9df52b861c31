//! Where a declared field sits (the family keys and name prefixes around it) and the templates
//! its name and description are filled from. Built for the tables of a thousand variables the
//! human FMU declares at every instantiation: entering a group or a family member copies
//! nothing, a name is formatted straight into a string of its length, and a family's template
//! is parsed once for all its members.

use std::borrow::Cow;

use super::{Attrs, Key};

/// Where a field is declared: the family keys and name prefixes around it, as a chain of
/// borrowed levels from the innermost out.
#[derive(Clone, Copy, Debug, Default)]
pub struct Scope<'a> {
    /// The enclosing level.
    outer: Option<&'a Scope<'a>>,
    /// The prefix this level adds (a group's), or "".
    prefix: &'a str,
    /// The family key this level adds, if it is a family member's.
    key: Option<&'a Key>,
}

impl<'a> Scope<'a> {
    /// This scope inside a group declared with `prefix`.
    pub fn with_prefix<'b>(&'b self, prefix: &'b str) -> Scope<'b> {
        Scope { outer: Some(self), prefix, key: None }
    }

    /// This scope for the member of a family with `key`.
    pub(super) fn with_key<'b>(&'b self, key: &'b Key) -> Scope<'b> {
        Scope { outer: Some(self), prefix: "", key: Some(key) }
    }

    /// Appends every level's prefix, outer to inner.
    fn push_prefixes(&self, out: &mut String) {
        if let Some(o) = self.outer {
            o.push_prefixes(out);
        }
        out.push_str(self.prefix);
    }

    /// Appends `_<key>` for every family key, outer to inner.
    fn push_keys(&self, out: &mut String) {
        if let Some(o) = self.outer {
            o.push_keys(out);
        }
        if let Some(k) = self.key {
            out.push('_');
            out.push_str(&k.name);
        }
    }

    /// The lengths [`Self::push_prefixes`] and [`Self::push_keys`] append.
    fn lengths(&self) -> (usize, usize) {
        let (p, k) = self.outer.map_or((0, 0), Scope::lengths);
        (p + self.prefix.len(), k + self.key.map_or(0, |key| 1 + key.name.len()))
    }

    /// The family keys, outer to inner, gathered once for a variable's name and description.
    pub(super) fn keys(&self) -> Keys<'a> {
        let mut keys = Keys { keys: [None; MAX_KEYS], n: 0 };
        let mut at = Some(self);
        while let Some(s) = at {
            if let Some(k) = s.key {
                assert!(keys.n < MAX_KEYS, "families nested deeper than {MAX_KEYS} keys");
                keys.keys[keys.n] = Some(k);
                keys.n += 1;
            }
            at = s.outer;
        }
        keys.keys[..keys.n].reverse();
        keys
    }

    /// The variable's name: see the module documentation of `declare`. `template` is the
    /// field's name parsed, when it has placeholders.
    pub(super) fn name(&self, attrs: &Attrs, template: Option<&Template>, k: &Keys<'_>) -> String {
        let (prefixes, keys) = self.lengths();
        let mut name;
        match template {
            Some(t) => {
                let len = prefixes + attrs.prefix.len() + t.len(k);
                name = String::with_capacity(len);
                self.push_prefixes(&mut name);
                name.push_str(attrs.prefix);
                t.render_into(k, &mut name);
            }
            None => {
                name =
                    String::with_capacity(prefixes + attrs.prefix.len() + attrs.name.len() + keys);
                self.push_prefixes(&mut name);
                name.push_str(attrs.prefix);
                name.push_str(attrs.name);
                self.push_keys(&mut name);
            }
        }
        name
    }
}

/// How many family keys may enclose a variable.
const MAX_KEYS: usize = 8;

/// The family keys around a variable, outer to inner.
pub(super) struct Keys<'a> {
    keys: [Option<&'a Key>; MAX_KEYS],
    n: usize,
}

impl<'a> Keys<'a> {
    /// The key of `level` (0 the outermost), if there are that many.
    fn get(&self, level: usize) -> Option<&'a Key> {
        self.keys[..self.n].get(level).copied().flatten()
    }

    /// The keys' names, for messages.
    fn names(&self) -> Vec<&'a str> {
        self.keys[..self.n].iter().flatten().map(|k| &*k.name).collect()
    }

    /// The description: the declaration's own text where it has no placeholder (borrowed, not
    /// copied), the template filled with these keys otherwise.
    pub(super) fn description(
        &self,
        text: &'static str,
        template: Option<&Template>,
    ) -> Cow<'static, str> {
        match template {
            Some(t) => {
                let mut out = String::with_capacity(t.len(self));
                t.render_into(self, &mut out);
                Cow::Owned(out)
            }
            None => Cow::Borrowed(text),
        }
    }
}

/// One piece of a [`Template`].
#[derive(Clone, Debug, PartialEq)]
enum Piece {
    /// Text kept as it is.
    Text(&'static str),
    /// `{L}` (the key's name, `text` `None`) or `{L.i}` (its text `i`).
    Key { level: usize, text: Option<usize> },
}

/// A name or description with placeholders `{L}` and `{L.i}`, parsed once for every member of
/// a family. Any other brace is text.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Template(Vec<Piece>);

impl Template {
    /// `text` parsed, if it has a brace at all.
    pub(super) fn parse(text: &'static str) -> Option<Template> {
        if !text.contains('{') {
            return None;
        }
        let mut pieces = Vec::new();
        let mut rest = text;
        while let Some(open) = rest.find('{') {
            let after = &rest[open + 1..];
            let placeholder =
                after.find('}').and_then(|close| Some((close, placeholder(&after[..close])?)));
            match placeholder {
                Some((close, p)) => {
                    pieces.push(Piece::Text(&rest[..open]));
                    pieces.push(p);
                    rest = &after[close + 1..];
                }
                None => {
                    pieces.push(Piece::Text(&rest[..=open]));
                    rest = after;
                }
            }
        }
        pieces.push(Piece::Text(rest));
        pieces.retain(|p| *p != Piece::Text(""));
        Some(Template(pieces))
    }

    /// The text a piece stands for in `scope`. Panics on a placeholder `scope` has no key or
    /// text for: an error in the model's declaration, caught by its tests.
    fn piece<'s>(p: &'s Piece, keys: &Keys<'s>) -> &'s str {
        match *p {
            Piece::Text(t) => t,
            Piece::Key { level, text } => {
                let key = keys.get(level).unwrap_or_else(|| missing(p, keys));
                match text {
                    None => &key.name,
                    Some(i) => key.text.get(i).copied().unwrap_or_else(|| missing(p, keys)),
                }
            }
        }
    }

    /// The length of the text filled with `keys`.
    fn len(&self, keys: &Keys<'_>) -> usize {
        self.0.iter().map(|p| Self::piece(p, keys).len()).sum()
    }

    /// Appends the text filled with `keys`.
    fn render_into(&self, keys: &Keys<'_>, out: &mut String) {
        self.0.iter().for_each(|p| out.push_str(Self::piece(p, keys)));
    }
}

/// The placeholder `inside` the braces stands for, if it is one (`L` or `L.i`, numbers).
fn placeholder(inside: &str) -> Option<Piece> {
    let (level, text) = match inside.split_once('.') {
        Some((l, t)) => (l.parse::<usize>().ok()?, Some(t.parse::<usize>().ok()?)),
        None => (inside.parse::<usize>().ok()?, None),
    };
    Some(Piece::Key { level, text })
}

/// A placeholder of a template that its scope's keys do not fill.
fn missing(p: &Piece, keys: &Keys<'_>) -> ! {
    let inside = match p {
        Piece::Key { level, text: Some(i) } => format!("{level}.{i}"),
        Piece::Key { level, text: None } => level.to_string(),
        Piece::Text(t) => t.to_string(),
    };
    panic!("the placeholder {{{inside}}} names no key text in {:?}", keys.names())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `text` filled in a scope with the keys `l` (texts "left", "L") and `2`.
    fn filled(text: &'static str) -> String {
        let (l, two) = (Key::new("l", &["left", "L"]), Key::new("2", &[]));
        let root = Scope::default();
        let group = root.with_prefix("g_");
        let outer = group.with_key(&l);
        let inner = outer.with_key(&two);
        inner.keys().description(text, Template::parse(text).as_ref()).into_owned()
    }

    #[test]
    fn placeholders_are_filled_and_other_braces_kept() {
        assert_eq!(filled("no braces"), "no braces");
        assert_eq!(filled("{0}: {1} of {0.0} ({0.1})"), "l: 2 of left (L)");
        assert_eq!(filled("{0}{1}"), "l2");
        assert_eq!(filled("a {text} and {x.1} and {} stay"), "a {text} and {x.1} and {} stay");
        assert_eq!(filled("{{0}} {0"), "{l} {0");
        assert_eq!(filled("}{1}{"), "}2{");
    }

    #[test]
    fn a_text_without_a_brace_is_borrowed_not_copied() {
        let text: &'static str = "plain";
        let d = Scope::default().keys().description(text, Template::parse(text).as_ref());
        assert!(matches!(d, Cow::Borrowed(t) if std::ptr::eq(t, text)));
    }

    #[test]
    fn a_name_is_prefixes_then_stem_then_keys() {
        let (l, two) = (Key::new("l", &[]), Key::new("2", &[]));
        let attrs = Attrs { name: "kp", prefix: "p_", ..Attrs::default() };
        let root = Scope::default();
        let group = root.with_prefix("g_");
        let outer = group.with_key(&l);
        let inner = outer.with_key(&two);
        let name = inner.name(&attrs, None, &inner.keys());
        assert_eq!((name.as_str(), name.capacity()), ("g_p_kp_l_2", 10));
        let t = Template::parse("{1}_of_{0}").expect("a template");
        assert_eq!(inner.name(&attrs, Some(&t), &inner.keys()), "g_p_2_of_l");
    }

    #[test]
    #[should_panic(expected = "the placeholder {2} names no key text in [\"l\", \"2\"]")]
    fn a_placeholder_beyond_the_keys_is_an_error_naming_them() {
        filled("{2}");
    }
}
