//! One declaration per variable: a model writes each group of its variables (parameters,
//! inputs, outputs) once, as a typed struct whose fields carry the variables' attributes, with
//! [`declare!`](crate::declare!). From that one declaration come the variable table's rows (in
//! declaration order), the struct of value references, the typed read from [`Values`] and the
//! write back into it.
//!
//! ```
//! use fmi2_export::declare::{numbered, Declared};
//! use fmi2_export::{ModelInfo, SpecBuilder, Values};
//!
//! fmi2_export::declare! {
//!     /// The parameters of a model.
//!     #[derive(Clone, Debug, PartialEq)]
//!     pub struct Params => ParamVrs {
//!         /// The internal step.
//!         pub dt: f64 = parameter { description: "internal step", unit: "s", start: 1e-3,
//!                                   range: (1e-6, 1.0) },
//!         /// One gain per joint: `kp_left`, `kp_right`.
//!         pub kp: [f64; 2] = parameter { per: ["left", "right"], unit: "N.m/rad",
//!                                        description: "{0}: stiffness", starts: |j| 10.0 * j as f64 },
//!     }
//! }
//!
//! let mut b = SpecBuilder::new(ModelInfo {
//!     model_name: "m".into(), model_identifier: "m".into(), description: String::new(),
//!     author: String::new(), version: "0".into(), needs_resources: false,
//!     default_start: 0.0, default_stop: 1.0, default_step: 0.1, documentation: Vec::new(),
//! });
//! let vrs = Params::declare_all(&mut b);
//! let spec = b.build();
//! assert_eq!(spec.var(vrs.kp[1]).unwrap().name, "kp_right");
//! let p = Params::read(&Values::from_spec(&spec), &vrs);
//! assert_eq!(p, Params { dt: 1e-3, kp: [0.0, 10.0] });
//! ```
//!
//! A field is `name: Type = kind { key: value, ... }`:
//! - `Type` is `f64` (Real), `i32` (Integer or enumeration), `bool` (Boolean), `String`, a
//!   struct declared with the same macro (a group: its fields' variables, named in the
//!   group's scope), or an array `[T; N]` of any of these: a family, one element per key of
//!   its `per` list.
//! - `kind` is `parameter`, `calculated_parameter`, `input`, `output`, `local`, or `group` for a
//!   field whose type is a declared struct (its own fields carry their kinds).
//! - the keys are the methods of [`Decl`]: `name`, `description`, `unit`, `min`, `max`,
//!   `range`, `enumeration`, `variability`, `initial`, `per`, `prefix`, `start`, for a
//!   family `starts` (the start of element `i`), and for an output `depends_on` (the inputs
//!   it depends on directly, its `<ModelStructure>` dependencies) and
//!   `initially_depends_on_all`.
//!
//! An output's dependencies are value references of inputs declared before it, usually in
//! another struct: a struct names what its keys refer to as a context,
//! `struct Outs => OutVrs (inputs: InputVrs) { ... }`, and is declared with
//! `Outs::declare_all(&mut b, &input_vrs)`; its keys then say `depends_on: inputs.u`.
//!
//! Names: a variable is named `<prefixes><name>` followed by `_<key>` for every family key in
//! its scope, outer to inner (`name` defaults to the field's name), unless `name` holds a
//! placeholder, when it is the whole name with the placeholders filled. Descriptions of family
//! members fill the same placeholders: `{0}` is the outermost key's name, `{1}` the next one's,
//! and `{0.1}` the outermost key's second text ([`Key::text`]).

use std::borrow::Cow;
use std::sync::Arc;

mod scope;

pub use scope::Scope;
use scope::Template;

use crate::model::{ModelError, ModelResult, Values};
use crate::spec::{
    Causality, Enumeration, Initial, ModelSpec, SpecBuilder, Value, Variability, Vr,
};

/// One key of a family: the suffix its member's name gets, and texts its descriptions use.
#[derive(Clone, Debug, PartialEq)]
pub struct Key {
    /// The suffix (`r_hip`): `{L}` in a template.
    pub name: Cow<'static, str>,
    /// Further texts about the key: `{L.0}`, `{L.1}`, ... in a template.
    pub text: Vec<&'static str>,
}

impl Key {
    /// A key whose texts are `text`.
    pub fn new(name: impl Into<Cow<'static, str>>, text: &[&'static str]) -> Key {
        Key { name: name.into(), text: text.to_vec() }
    }
}

/// What a family's `per` accepts: a list of suffixes, of (suffix, text) pairs, or of keys.
pub trait IntoKeys {
    /// The keys, in the family's order (shared by the family's members, not copied).
    fn into_keys(self) -> Arc<[Key]>;
}

impl<const N: usize> IntoKeys for [&'static str; N] {
    fn into_keys(self) -> Arc<[Key]> {
        self.iter().map(|n| Key { name: Cow::Borrowed(*n), text: Vec::new() }).collect()
    }
}

impl<const N: usize> IntoKeys for [(&'static str, &'static str); N] {
    fn into_keys(self) -> Arc<[Key]> {
        self.iter().map(|(n, t)| Key::new(*n, &[t])).collect()
    }
}

impl IntoKeys for Vec<Key> {
    fn into_keys(self) -> Arc<[Key]> {
        self.into()
    }
}

/// Keys `1`, `2`, ..., `n` (harmonics, for example).
pub fn numbered(n: usize) -> Vec<Key> {
    (1..=n).map(|l| Key::new(l.to_string(), &[])).collect()
}

/// The pairs `(keys[i], keys[k])` that `keep(i, k)` selects, row by row: named `<a>_<b>`, with
/// the two names as texts `{L.0}` and `{L.1}`.
pub fn pairs(keys: &[&'static str], keep: impl Fn(usize, usize) -> bool) -> Vec<Key> {
    let mut out = Vec::new();
    for (i, a) in keys.iter().enumerate() {
        for (k, b) in keys.iter().enumerate() {
            if keep(i, k) {
                out.push(Key::new(format!("{a}_{b}"), &[a, b]));
            }
        }
    }
    out
}

/// The attributes of one declared field, whatever its type. Texts are the declaration's own
/// (`&'static str`) and the keys shared, so a family hands them to its members without copies.
#[derive(Clone, Debug, Default)]
pub struct Attrs {
    causality: Option<Causality>,
    name: &'static str,
    description: &'static str,
    unit: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
    enumeration: Option<&'static Enumeration>,
    variability: Option<Variability>,
    initial: Option<Initial>,
    keys: Option<Arc<[Key]>>,
    prefix: &'static str,
    depends_on: Vec<Vr>,
    initial_depends_on_all: bool,
    /// `name` parsed, when it has placeholders: parsed once by a family for its members.
    name_template: Option<Arc<Template>>,
    /// `description` parsed likewise.
    description_template: Option<Arc<Template>>,
}

impl Attrs {
    /// The prefix a group field declares for its members' names.
    pub fn prefix_of_members(&self) -> &'static str {
        self.prefix
    }
}

/// The kinds a field is declared with (`parameter { ... }`); `group` for a declared struct.
#[allow(non_upper_case_globals)]
pub mod kind {
    use crate::spec::Causality;
    /// A fixed parameter.
    pub const parameter: Option<Causality> = Some(Causality::Parameter);
    /// A parameter the model computes at initialization.
    pub const calculated_parameter: Option<Causality> = Some(Causality::CalculatedParameter);
    /// An input.
    pub const input: Option<Causality> = Some(Causality::Input);
    /// An output.
    pub const output: Option<Causality> = Some(Causality::Output);
    /// A local variable.
    pub const local: Option<Causality> = Some(Causality::Local);
    /// A declared struct, whose fields carry their own kinds.
    pub const group: Option<Causality> = None;
}

/// Builder methods that set one field of a [`Decl`] each.
macro_rules! setters {
    ($($(#[$m:meta])* $f:ident($a:ident: $t:ty) => $($path:ident).+ = $v:expr;)*) => {$(
        $(#[$m])*
        pub fn $f(mut self, $a: $t) -> Self {
            self.$($path).+ = $v;
            self
        }
    )*};
}

/// One field's declaration: its attributes and, when given, its start value. The macro turns
/// each `key: value` of a field into the method call `.key(value)`.
#[derive(Clone, Debug)]
pub struct Decl<T> {
    /// Everything but the start value.
    pub attrs: Attrs,
    /// The start value, when the declaration gives one.
    pub start: Option<T>,
}

impl<T> Decl<T> {
    /// A field of this kind, named after it unless `name` says otherwise.
    pub fn new(causality: Option<Causality>, field: &'static str) -> Self {
        let attrs = Attrs { causality, name: field, ..Attrs::default() };
        Decl { attrs, start: None }
    }
    setters! {
        /// The variable's name (or a family's stem), in place of the field's.
        name(name: &'static str) => attrs.name = name;
        /// The description (a template for family members).
        description(d: &'static str) => attrs.description = d;
        /// The unit of a Real.
        unit(u: &'static str) => attrs.unit = Some(u);
        /// The declared (and enforced) minimum, inclusive.
        min(lo: f64) => attrs.min = Some(lo);
        /// The declared (and enforced) maximum, inclusive.
        max(hi: f64) => attrs.max = Some(hi);
        /// The enumeration of an Integer: its items are the only values, and its range.
        enumeration(e: &'static Enumeration) => attrs.enumeration = Some(e);
        /// A variability other than the one the causality implies.
        variability(v: Variability) => attrs.variability = Some(v);
        /// An `initial` other than the one the causality implies.
        initial(i: Initial) => attrs.initial = Some(i);
        /// Put before the name of every variable in the field (a group's members, for example).
        prefix(p: &'static str) => attrs.prefix = p;
        /// At initialization the output depends on every known (every exact parameter and
        /// every input): its `<InitialUnknowns>` entry lists none, FMI 2.0's "depends on all".
        initially_depends_on_all(all: bool) => attrs.initial_depends_on_all = all;
        /// The start value.
        start(v: T) => start = Some(v);
    }
    /// `min` and `max`.
    pub fn range(self, (lo, hi): (f64, f64)) -> Self {
        self.min(lo).max(hi)
    }
    /// A family's keys, one per element of the array.
    pub fn per(mut self, keys: impl IntoKeys) -> Self {
        self.attrs.keys = Some(keys.into_keys());
        self
    }
    /// The inputs an output depends on directly (its direct feedthrough, the `Dependencies`
    /// of its `<ModelStructure>` entry), as value references of inputs declared before it;
    /// every member of a family gets the same list.
    pub fn depends_on(mut self, inputs: impl AsRef<[Vr]>) -> Self {
        self.attrs.depends_on = inputs.as_ref().to_vec();
        self
    }
}

impl<T, const N: usize> Decl<[T; N]> {
    /// A family's start values, element by element.
    pub fn starts(mut self, f: impl FnMut(usize) -> T) -> Self {
        self.start = Some(std::array::from_fn(f));
        self
    }
}

/// A type that can be declared: a scalar, a family (array) or a declared struct.
pub trait Declared: Sized {
    /// Its value references: a [`Vr`], an array of them, or the struct's value-reference
    /// struct.
    type Vrs: Clone + std::fmt::Debug;
    /// What its declaration refers to besides its own fields: `()`, or for a struct declared
    /// with a context (`struct Outs => OutVrs (ctx: Type)`), that type, typically the value
    /// references of the inputs its outputs depend on.
    type Context;
    /// How many rows it adds: the table's builder reserves them at once.
    const COUNT: usize;
    /// Adds its rows to `b`, in order, starting at `start`, and returns their references.
    fn declare(
        b: &mut SpecBuilder,
        attrs: &Attrs,
        scope: &Scope<'_>,
        start: &Self,
        context: &Self::Context,
    ) -> Self::Vrs;
    /// Its value in `values`.
    fn read(values: &Values, vrs: &Self::Vrs) -> Self;
    /// Writes it into `values`.
    fn write(&self, values: &mut Values, vrs: &Self::Vrs);
    /// The start values the declaration gives (zero, false, empty where it gives none).
    fn declared_start(context: &Self::Context) -> Self;
    /// The first Real that is not finite: its value reference and value.
    fn first_non_finite(&self, vrs: &Self::Vrs) -> Option<(Vr, f64)>;
}

/// Adds one scalar row with the attributes of its declaration.
fn declare_scalar(b: &mut SpecBuilder, attrs: &Attrs, scope: &Scope<'_>, start: Value) -> Vr {
    let causality =
        attrs.causality.unwrap_or_else(|| panic!("{} is declared as a group", attrs.name));
    let (mut name_t, mut description_t) = (None, None);
    let name_t = template(&attrs.name_template, attrs.name, &mut name_t);
    let description_t =
        template(&attrs.description_template, attrs.description, &mut description_t);
    let keys = scope.keys();
    let name = scope.name(attrs, name_t, &keys);
    if causality == Causality::Independent {
        panic!("{name}: the independent variable is not declared");
    }
    if !attrs.depends_on.is_empty() {
        assert!(causality == Causality::Output, "{name}: only an output has `depends_on`");
    }
    let description = keys.description(attrs.description, description_t);
    let mut v = b.push(name, causality, start, description);
    if let Some(u) = attrs.unit {
        v = v.unit_text(u);
    }
    if let Some(lo) = attrs.min {
        v = v.min(lo);
    }
    if let Some(hi) = attrs.max {
        v = v.max(hi);
    }
    if let Some(e) = attrs.enumeration {
        v = v.enumeration(e);
    }
    if let Some(x) = attrs.variability {
        v = v.variability(x);
    }
    if let Some(i) = attrs.initial {
        v = v.initial(i);
    }
    if !attrs.depends_on.is_empty() {
        v = v.depends_on(&attrs.depends_on);
    }
    if attrs.initial_depends_on_all {
        v = v.initially_depends_on_all();
    }
    v.vr()
}

/// The parsed template of `text`: the family's (`cached`), or parsed here into `slot`.
fn template<'t>(
    cached: &'t Option<Arc<Template>>,
    text: &'static str,
    slot: &'t mut Option<Template>,
) -> Option<&'t Template> {
    match cached {
        Some(t) => Some(t),
        None => {
            *slot = Template::parse(text);
            slot.as_ref()
        }
    }
}

/// The scalar types and how each travels in [`Values`].
macro_rules! scalar {
    ($t:ty, $variant:ident, $zero:expr, $get:ident, $set:ident, $non_finite:expr) => {
        impl Declared for $t {
            type Vrs = Vr;
            type Context = ();
            const COUNT: usize = 1;
            fn declare(
                b: &mut SpecBuilder,
                attrs: &Attrs,
                scope: &Scope<'_>,
                start: &Self,
                _: &(),
            ) -> Vr {
                declare_scalar(b, attrs, scope, Value::$variant(*start))
            }
            fn read(values: &Values, vr: &Vr) -> Self {
                values.$get(*vr)
            }
            fn write(&self, values: &mut Values, vr: &Vr) {
                values.$set(*vr, *self)
            }
            fn declared_start(_: &()) -> Self {
                $zero
            }
            fn first_non_finite(&self, vr: &Vr) -> Option<(Vr, f64)> {
                let non_finite: fn(&Self) -> Option<f64> = $non_finite;
                non_finite(self).map(|x| (*vr, x))
            }
        }
    };
}

scalar!(f64, Real, 0.0, real, set_real, |x| (!x.is_finite()).then_some(*x));
scalar!(i32, Integer, 0, integer, set_integer, |_| None);
scalar!(bool, Boolean, false, boolean, set_boolean, |_| None);

impl Declared for String {
    type Vrs = Vr;
    type Context = ();
    const COUNT: usize = 1;
    fn declare(b: &mut SpecBuilder, attrs: &Attrs, scope: &Scope<'_>, start: &Self, _: &()) -> Vr {
        declare_scalar(b, attrs, scope, Value::String(start.clone()))
    }
    fn read(values: &Values, vr: &Vr) -> Self {
        values.string(*vr).to_string()
    }
    fn write(&self, values: &mut Values, vr: &Vr) {
        values.set_string(*vr, self)
    }
    fn declared_start(_: &()) -> Self {
        String::new()
    }
    fn first_non_finite(&self, _: &Vr) -> Option<(Vr, f64)> {
        None
    }
}

/// A family: element `i` is declared in the scope of key `i` of `per`, with the family's
/// context.
impl<T: Declared, const N: usize> Declared for [T; N] {
    type Vrs = [T::Vrs; N];
    type Context = T::Context;
    const COUNT: usize = N * T::COUNT;
    fn declare(
        b: &mut SpecBuilder,
        attrs: &Attrs,
        scope: &Scope<'_>,
        start: &Self,
        context: &T::Context,
    ) -> Self::Vrs {
        let keys = attrs.keys.as_ref().unwrap_or_else(|| {
            panic!("the family {} of {N} variables has no `per` list", attrs.name)
        });
        assert_eq!(
            keys.len(),
            N,
            "the family {} has {N} members but {} keys",
            attrs.name,
            keys.len()
        );
        // The members' attributes: the family's, but for its keys (a shared list, so the
        // copy is a count, not a list), with its name and description parsed once for all.
        let inner = Attrs {
            keys: None,
            name_template: Template::parse(attrs.name).map(Arc::new),
            description_template: Template::parse(attrs.description).map(Arc::new),
            ..attrs.clone()
        };
        std::array::from_fn(|i| {
            T::declare(b, &inner, &scope.with_key(&keys[i]), &start[i], context)
        })
    }
    fn read(values: &Values, vrs: &Self::Vrs) -> Self {
        std::array::from_fn(|i| T::read(values, &vrs[i]))
    }
    fn write(&self, values: &mut Values, vrs: &Self::Vrs) {
        for (x, vr) in self.iter().zip(vrs) {
            x.write(values, vr);
        }
    }
    fn declared_start(context: &T::Context) -> Self {
        std::array::from_fn(|_| T::declared_start(context))
    }
    fn first_non_finite(&self, vrs: &Self::Vrs) -> Option<(Vr, f64)> {
        self.iter().zip(vrs).find_map(|(x, vr)| x.first_non_finite(vr))
    }
}

/// `Ok` when every Real of `value` is finite; otherwise an error naming the first that is not
/// ("parameter dt = NaN is not finite", "input q_r = inf is not finite").
pub fn check_finite<T: Declared>(value: &T, vrs: &T::Vrs, spec: &ModelSpec) -> ModelResult {
    let Some((vr, x)) = value.first_non_finite(vrs) else { return Ok(()) };
    let (kind, name) = match spec.var(vr) {
        Some(v) => {
            let kind = match v.causality {
                Causality::Parameter => "parameter",
                Causality::Input => "input",
                _ => "variable",
            };
            (kind, v.name.as_str())
        }
        None => ("variable", "?"),
    };
    Err(ModelError::error(format!("{kind} {name} = {x} is not finite")))
}

/// Declares structs whose fields are variables (see the [module documentation](crate::declare)):
///
/// ```text
/// declare! {
///     /// docs, derives
///     pub struct Values => ValueReferences (context: Context) {
///         /// docs
///         pub field: Type = kind { key: value, ... },
///         pub group_field: Group = group(expression) { key: value, ... },
///     }
/// }
/// ```
///
/// generates `Values` (the typed values), `ValueReferences` (their value references, same
/// field names) and `impl Declared for Values`, plus `Values::declare_all(&mut SpecBuilder)`
/// (adds the rows in field order at the declared starts), `Values::read(&Values, &Vrs)` and
/// `value.write(&mut Values, &Vrs)`.
///
/// The context `(name: Type)` is optional: with it, `declare_all` takes a `&Type` too, and the
/// fields' keys may use `name` (a `&Type`), typically an output's
/// `depends_on: name.q` on the value references of inputs declared before. A group field
/// whose struct has a context is given it as `group(expression) { ... }`, the expression a
/// `Type` evaluated where the enclosing struct's keys are.
#[macro_export]
macro_rules! declare {
    ($(
        $(#[$smeta:meta])*
        $svis:vis struct $name:ident => $vrs:ident $( ( $ctx:ident : $cty:ty ) )? {
            $(
                $(#[$fmeta:meta])*
                $fvis:vis $field:ident : $ty:ty = $kind:ident $( ( $fctx:expr ) )?
                    { $($key:ident : $val:expr),* $(,)? }
            ),* $(,)?
        }
    )*) => {$(
        $(#[$smeta])*
        $svis struct $name {
            $( $(#[$fmeta])* $fvis $field: $ty, )*
        }

        #[doc = concat!("The value references of [`", stringify!($name), "`], field by field.")]
        #[derive(Clone, Debug)]
        $svis struct $vrs {
            $(
                #[doc = concat!("The value references of `", stringify!($field), "`.")]
                pub $field: <$ty as $crate::declare::Declared>::Vrs,
            )*
        }

        impl $crate::declare::Declared for $name {
            type Vrs = $vrs;
            type Context = $crate::__declare_context_type!($($cty)?);
            const COUNT: usize = 0 $( + <$ty as $crate::declare::Declared>::COUNT )*;
            fn declare(
                b: &mut $crate::SpecBuilder,
                attrs: &$crate::declare::Attrs,
                scope: &$crate::declare::Scope<'_>,
                start: &Self,
                context: &Self::Context,
            ) -> $vrs {
                $( let $ctx: &$cty = context; let _ = $ctx; )?
                let _ = context;
                let scope = scope.with_prefix(attrs.prefix_of_members());
                $vrs { $(
                    $field: {
                        let d = $crate::declare::Decl::<$ty>::new(
                            $crate::declare::kind::$kind, stringify!($field)
                        ) $(.$key($val))*;
                        <$ty as $crate::declare::Declared>::declare(
                            b, &d.attrs, &scope, &start.$field,
                            $crate::__declare_context_ref!($($fctx)?),
                        )
                    },
                )* }
            }
            fn read(values: &$crate::Values, vrs: &$vrs) -> Self {
                $name { $(
                    $field: <$ty as $crate::declare::Declared>::read(values, &vrs.$field),
                )* }
            }
            fn write(&self, values: &mut $crate::Values, vrs: &$vrs) {
                $( $crate::declare::Declared::write(&self.$field, values, &vrs.$field); )*
            }
            fn declared_start(context: &Self::Context) -> Self {
                $( let $ctx: &$cty = context; let _ = $ctx; )?
                let _ = context;
                $name { $(
                    $field: $crate::declare::Decl::<$ty>::new(
                        $crate::declare::kind::$kind, stringify!($field)
                    ) $(.$key($val))*
                    .start
                    .unwrap_or_else(|| <$ty as $crate::declare::Declared>::declared_start(
                        $crate::__declare_context_ref!($($fctx)?),
                    )),
                )* }
            }
            fn first_non_finite(&self, vrs: &$vrs) -> Option<($crate::Vr, f64)> {
                None $( .or_else(|| {
                    $crate::declare::Declared::first_non_finite(&self.$field, &vrs.$field)
                }) )*
            }
        }

        impl $name {
            /// Adds every field's variables to the table, in field order, at their declared
            /// start values; returns their value references.
            #[allow(dead_code)]
            $svis fn declare_all(b: &mut $crate::SpecBuilder $(, $ctx: &$cty)?) -> $vrs {
                let context = $crate::__declare_context_ref!($(*$ctx)?);
                let start = <Self as $crate::declare::Declared>::declared_start(context);
                let attrs = $crate::declare::Attrs::default();
                let scope = $crate::declare::Scope::default();
                b.reserve(<Self as $crate::declare::Declared>::COUNT);
                <Self as $crate::declare::Declared>::declare(b, &attrs, &scope, &start, context)
            }
            /// Every field's value as `values` holds it.
            #[allow(dead_code)]
            $svis fn read(values: &$crate::Values, vrs: &$vrs) -> Self {
                <Self as $crate::declare::Declared>::read(values, vrs)
            }
            /// Writes every field into `values`.
            #[allow(dead_code)]
            $svis fn write(&self, values: &mut $crate::Values, vrs: &$vrs) {
                <Self as $crate::declare::Declared>::write(self, values, vrs)
            }
        }
    )*};
}

/// The context type of a declared struct: the one it names, `()` without one.
#[doc(hidden)]
#[macro_export]
macro_rules! __declare_context_type {
    () => {
        ()
    };
    ($t:ty) => {
        $t
    };
}

/// A field's context: a reference to the expression it is given, `&()` without one.
#[doc(hidden)]
#[macro_export]
macro_rules! __declare_context_ref {
    () => {
        &()
    };
    ($e:expr) => {
        &$e
    };
}
