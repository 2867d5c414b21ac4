//! `#[derive(fmi2::Variables)]`: a struct's fields declared once as FMI 2.0 variables.
//!
//! The attribute grammar and the generated items are documented on the trait
//! `fmi2::Variables` (in `fmi2/src/variables.rs`); this crate only turns the attributes into
//! calls of that module's runtime helpers, so that the rules (default variability, initial,
//! start values, names of array elements) live in one place, in ordinary code.

use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as TokenStream2};
use quote::{format_ident, quote};
use syn::{
    parse::ParseStream, punctuated::Punctuated, spanned::Spanned, Attribute, Data, DeriveInput,
    Error, Expr, Fields, Ident, Lit, LitStr, Meta, Token, Type,
};

/// Derives `fmi2::Variables` for a struct with named fields; see the trait's documentation.
#[proc_macro_derive(Variables, attributes(fmi))]
pub fn derive_variables(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as DeriveInput);
    match expand(&input) {
        Ok(ts) => ts.into(),
        Err(e) => e.to_compile_error().into(),
    }
}

/// Attributes of the struct.
#[derive(Default)]
struct StructAttrs {
    causality: Option<LitStr>,
    default: bool,
}

/// Attributes of one field.
#[derive(Default)]
struct FieldAttrs {
    causality: Option<LitStr>,
    name: Option<LitStr>,
    start: Option<Expr>,
    unit: Option<LitStr>,
    min: Option<Expr>,
    max: Option<Expr>,
    /// Strict lower bound (`gt = expr`), exclusive with `min`.
    gt: Option<Expr>,
    /// Strict upper bound (`lt = expr`), exclusive with `max`.
    lt: Option<Expr>,
    tunable: bool,
    variability: Option<LitStr>,
    calculated: bool,
    calculated_from: Option<Vec<LitStr>>,
    len: Option<Expr>,
    matrix: Option<(Expr, Expr)>,
    skip: bool,
}

/// How a field maps to variables.
enum Shape {
    /// One variable of type `T`.
    Scalar(Type),
    /// `[T; N]`: `name[1]` .. `name[N]`.
    Array(Type, Expr),
    /// `Vec<T>` with `len`: `name[1]` .. `name[len]`.
    Vec(Type, Expr),
    /// `Vec<T>` with `matrix = (rows, cols)`: `name[1,1]` .. `name[rows,cols]`, row-major.
    Matrix(Type, Expr, Expr),
}

fn parse_struct_attrs(attrs: &[Attribute]) -> syn::Result<StructAttrs> {
    let mut out = StructAttrs::default();
    for attr in attrs.iter().filter(|a| a.path().is_ident("fmi")) {
        attr.parse_nested_meta(|meta| {
            if meta.path.is_ident("causality") {
                out.causality = Some(meta.value()?.parse()?);
            } else if meta.path.is_ident("default") {
                out.default = true;
            } else {
                return Err(meta.error("expected `causality = \"...\"` or `default`"));
            }
            Ok(())
        })?;
    }
    Ok(out)
}

fn parse_field_attrs(attrs: &[Attribute]) -> syn::Result<FieldAttrs> {
    let mut out = FieldAttrs::default();
    for attr in attrs.iter().filter(|a| a.path().is_ident("fmi")) {
        attr.parse_nested_meta(|meta| {
            let p = &meta.path;
            if p.is_ident("causality") {
                out.causality = Some(meta.value()?.parse()?);
            } else if p.is_ident("name") {
                out.name = Some(meta.value()?.parse()?);
            } else if p.is_ident("start") {
                out.start = Some(meta.value()?.parse()?);
            } else if p.is_ident("unit") {
                out.unit = Some(meta.value()?.parse()?);
            } else if p.is_ident("min") {
                out.min = Some(meta.value()?.parse()?);
            } else if p.is_ident("max") {
                out.max = Some(meta.value()?.parse()?);
            } else if p.is_ident("gt") {
                out.gt = Some(meta.value()?.parse()?);
            } else if p.is_ident("lt") {
                out.lt = Some(meta.value()?.parse()?);
            } else if p.is_ident("tunable") {
                out.tunable = true;
            } else if p.is_ident("variability") {
                out.variability = Some(meta.value()?.parse()?);
            } else if p.is_ident("calculated") {
                out.calculated = true;
            } else if p.is_ident("calculated_from") {
                let input: ParseStream = meta.value()?;
                let content;
                syn::bracketed!(content in input);
                let list = Punctuated::<LitStr, Token![,]>::parse_terminated(&content)?;
                out.calculated_from = Some(list.into_iter().collect());
            } else if p.is_ident("len") {
                out.len = Some(meta.value()?.parse()?);
            } else if p.is_ident("matrix") {
                let input: ParseStream = meta.value()?;
                let content;
                syn::parenthesized!(content in input);
                let list = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?;
                if list.len() != 2 {
                    return Err(meta.error("matrix = (rows, cols)"));
                }
                let mut it = list.into_iter();
                out.matrix = Some((it.next().unwrap(), it.next().unwrap()));
            } else if p.is_ident("skip") {
                out.skip = true;
            } else {
                return Err(meta.error("unknown fmi attribute"));
            }
            Ok(())
        })?;
    }
    Ok(out)
}

/// The doc comment: lines trimmed, empty ones dropped, joined by a space.
fn description(attrs: &[Attribute]) -> String {
    let mut lines = Vec::new();
    for attr in attrs.iter().filter(|a| a.path().is_ident("doc")) {
        if let Meta::NameValue(nv) = &attr.meta {
            if let Expr::Lit(l) = &nv.value {
                if let Lit::Str(s) = &l.lit {
                    let v = s.value();
                    let t = v.trim();
                    if !t.is_empty() {
                        lines.push(t.to_string());
                    }
                }
            }
        }
    }
    lines.join(" ")
}

fn causality_path(lit: &LitStr) -> syn::Result<TokenStream2> {
    Ok(match lit.value().as_str() {
        "parameter" => quote!(::fmi2::Causality::Parameter),
        "calculated_parameter" => quote!(::fmi2::Causality::CalculatedParameter),
        "input" => quote!(::fmi2::Causality::Input),
        "output" => quote!(::fmi2::Causality::Output),
        "local" => quote!(::fmi2::Causality::Local),
        _ => {
            return Err(Error::new(
                lit.span(),
                "causality: parameter | calculated_parameter | input | output | local",
            ))
        }
    })
}

fn variability_path(lit: &LitStr) -> syn::Result<TokenStream2> {
    Ok(match lit.value().as_str() {
        "constant" => quote!(::fmi2::Variability::Constant),
        "fixed" => quote!(::fmi2::Variability::Fixed),
        "tunable" => quote!(::fmi2::Variability::Tunable),
        "discrete" => quote!(::fmi2::Variability::Discrete),
        "continuous" => quote!(::fmi2::Variability::Continuous),
        _ => {
            return Err(Error::new(
                lit.span(),
                "variability: constant | fixed | tunable | discrete | continuous",
            ))
        }
    })
}

/// `Vec<T>` → `T`.
fn vec_elem(ty: &Type) -> Option<Type> {
    let Type::Path(tp) = ty else { return None };
    let seg = tp.path.segments.last()?;
    if seg.ident != "Vec" {
        return None;
    }
    let syn::PathArguments::AngleBracketed(args) = &seg.arguments else {
        return None;
    };
    match args.args.first()? {
        syn::GenericArgument::Type(t) => Some(t.clone()),
        _ => None,
    }
}

fn shape(ty: &Type, fa: &FieldAttrs, span: Span) -> syn::Result<Shape> {
    if let Type::Array(arr) = ty {
        if fa.len.is_some() || fa.matrix.is_some() {
            return Err(Error::new(span, "an array has its length in its type"));
        }
        return Ok(Shape::Array((*arr.elem).clone(), arr.len.clone()));
    }
    if let Some(elem) = vec_elem(ty) {
        return match (&fa.len, &fa.matrix) {
            (Some(l), None) => Ok(Shape::Vec(elem, l.clone())),
            (None, Some((r, c))) => Ok(Shape::Matrix(elem, r.clone(), c.clone())),
            _ => Err(Error::new(
                span,
                "a Vec field needs exactly one of `len = expr` or `matrix = (rows, cols)`",
            )),
        };
    }
    if fa.len.is_some() || fa.matrix.is_some() {
        return Err(Error::new(span, "`len` and `matrix` need a Vec field"));
    }
    Ok(Shape::Scalar(ty.clone()))
}

/// The start expression as a value of the element type (a string literal becomes a String).
fn start_value(e: &Expr) -> TokenStream2 {
    if let Expr::Lit(l) = e {
        if let Lit::Str(s) = &l.lit {
            return quote!(::std::string::String::from(#s));
        }
    }
    quote!(#e)
}

fn opt_f64(e: Option<&Expr>) -> TokenStream2 {
    match e {
        Some(e) => quote!(::core::option::Option::Some((#e) as f64)),
        None => quote!(::core::option::Option::None),
    }
}

/// The generated pieces of every field, in field order.
#[derive(Default)]
struct Generated {
    vars_fields: Vec<TokenStream2>,
    declares: Vec<TokenStream2>,
    var_idents: Vec<TokenStream2>,
    reads: Vec<TokenStream2>,
    reads_into: Vec<TokenStream2>,
    writes: Vec<TokenStream2>,
    defaults: Vec<TokenStream2>,
    checks: Vec<TokenStream2>,
}

/// What the code of one declared field is made of, whatever its shape.
struct FieldParts<'f> {
    ident: &'f Ident,
    fvis: &'f syn::Visibility,
    local: Ident,
    fmi_name: String,
    elem_ty: Type,
    start: TokenStream2,
    attrs: TokenStream2,
    handle: TokenStream2,
    default_elem: TokenStream2,
    has_range: bool,
    fdoc: String,
}

/// Adds the code of field `f` to `g`.
fn field(f: &syn::Field, sa: &StructAttrs, g: &mut Generated) -> syn::Result<()> {
    let ident: &Ident = f.ident.as_ref().expect("named field");
    let fa = parse_field_attrs(&f.attrs)?;
    if fa.skip {
        g.reads
            .push(quote!(#ident: ::core::default::Default::default()));
        g.defaults
            .push(quote!(#ident: ::core::default::Default::default()));
        return Ok(());
    }
    let sh = shape(&f.ty, &fa, f.span())?;
    let parts = field_parts(f, ident, &fa, sa, &sh)?;
    match &sh {
        Shape::Scalar(_) => scalar_code(&parts, g),
        Shape::Array(_, len) => array_code(&parts, len, g),
        Shape::Vec(_, l) => {
            let fmi_name = &parts.fmi_name;
            let names = quote!(::fmi2::indexed(#fmi_name, #l));
            vec_code(&parts, names, quote!((#l)), g)
        }
        Shape::Matrix(_, r, c) => {
            let fmi_name = &parts.fmi_name;
            let names = quote!(::fmi2::variables::matrix_names(#fmi_name, #r, #c));
            vec_code(&parts, names, quote!((#r) * (#c)), g)
        }
    }
    let local = &parts.local;
    g.var_idents.push(quote!(#ident: #local));
    Ok(())
}

/// The attributes of a declared field as tokens.
fn field_parts<'f>(
    f: &'f syn::Field,
    ident: &'f Ident,
    fa: &FieldAttrs,
    sa: &StructAttrs,
    sh: &Shape,
) -> syn::Result<FieldParts<'f>> {
    // Not the field's name: a field called `n` would hide the channel count.
    let local = format_ident!("__fmi_{}", ident);
    let caus_lit = fa
        .causality
        .clone()
        .or_else(|| sa.causality.clone())
        .ok_or_else(|| {
            Error::new(
                f.span(),
                "no causality: give #[fmi(causality = \"...\")] on the struct or the field",
            )
        })?;
    let causality = causality_path(&caus_lit)?;
    let fmi_name = fa
        .name
        .as_ref()
        .map(|l| l.value())
        .unwrap_or_else(|| ident.to_string());
    let desc = description(&f.attrs);
    let unit = match &fa.unit {
        Some(u) => quote!(::core::option::Option::Some(#u)),
        None => quote!(::core::option::Option::None),
    };
    if fa.min.is_some() && fa.gt.is_some() {
        return Err(Error::new(f.span(), "`min` and `gt` exclude each other"));
    }
    if fa.max.is_some() && fa.lt.is_some() {
        return Err(Error::new(f.span(), "`max` and `lt` exclude each other"));
    }
    let min = opt_f64(fa.min.as_ref().or(fa.gt.as_ref()));
    let max = opt_f64(fa.max.as_ref().or(fa.lt.as_ref()));
    let min_exclusive = fa.gt.is_some();
    let max_exclusive = fa.lt.is_some();
    let variability = match (&fa.variability, fa.tunable) {
        (Some(v), false) => {
            let p = variability_path(v)?;
            quote!(::core::option::Option::Some(#p))
        }
        (None, true) => quote!(::core::option::Option::Some(::fmi2::Variability::Tunable)),
        (None, false) => quote!(::core::option::Option::None),
        (Some(v), true) => {
            return Err(Error::new(
                v.span(),
                "`tunable` and `variability` exclude each other",
            ))
        }
    };
    let calculated = fa.calculated || fa.calculated_from.is_some();
    let calc_from = match &fa.calculated_from {
        Some(list) => quote!(::core::option::Option::Some(&[#(#list),*][..])),
        None => quote!(::core::option::Option::None),
    };
    let elem_ty = match sh {
        Shape::Scalar(t) | Shape::Array(t, _) | Shape::Vec(t, _) | Shape::Matrix(t, _, _) => {
            t.clone()
        }
    };
    let start = match &fa.start {
        Some(e) => {
            let v = start_value(e);
            quote!(::core::option::Option::Some::<#elem_ty>(#v))
        }
        None => quote!(::core::option::Option::None::<#elem_ty>),
    };
    let attrs = quote! {
        ::fmi2::variables::Attrs {
            causality: #causality,
            description: #desc,
            unit: #unit,
            min: #min,
            max: #max,
            min_exclusive: #min_exclusive,
            max_exclusive: #max_exclusive,
            variability: #variability,
            calculated: #calculated,
            calculated_from: #calc_from,
        }
    };
    let handle = quote!(<#elem_ty as ::fmi2::variables::Scalar>::Handle);
    let default_elem = match &fa.start {
        Some(e) => start_value(e),
        None => quote!(<#elem_ty as ::fmi2::variables::Scalar>::default_start()),
    };
    let fdoc = format!("Handle(s) of `{fmi_name}`.");
    Ok(FieldParts {
        ident,
        fvis: &f.vis,
        local,
        fmi_name,
        elem_ty,
        start,
        attrs,
        handle,
        default_elem,
        has_range: fa.min.is_some() || fa.max.is_some() || fa.gt.is_some() || fa.lt.is_some(),
        fdoc,
    })
}

/// What an array and a `Vec` share: reading into, writing and checking element by element.
fn elementwise_code(p: &FieldParts, g: &mut Generated) {
    let FieldParts {
        ident,
        fmi_name,
        attrs,
        ..
    } = p;
    g.reads_into.push(quote! {
        for (x, h) in self.#ident.iter_mut().zip(vars.#ident.iter()) {
            ::fmi2::variables::Scalar::read_into(x, values, *h)
                .map_err(|e| ::std::format!("{} {e}", #fmi_name))?;
        }
    });
    g.writes.push(quote! {
        for (x, h) in self.#ident.iter().zip(vars.#ident.iter()) {
            ::fmi2::variables::Scalar::write(x, values, *h);
        }
    });
    if p.has_range {
        g.checks.push(quote! {
            for (i, x) in self.#ident.iter().enumerate() {
                ::fmi2::variables::check_range(
                    &::std::format!("{}[{}]", #fmi_name, i + 1), x, &#attrs)?;
            }
        });
    }
}

/// A scalar field: one variable.
fn scalar_code(p: &FieldParts, g: &mut Generated) {
    let FieldParts {
        ident,
        fvis,
        local,
        fmi_name,
        elem_ty,
        start,
        attrs,
        handle,
        default_elem,
        fdoc,
        ..
    } = p;
    g.vars_fields
        .push(quote!(#[doc = #fdoc] #fvis #ident: #handle));
    g.declares.push(quote! {
        let #local = ::fmi2::variables::declare_scalar::<#elem_ty>(
            b, #fmi_name, #start.as_ref(), &#attrs);
    });
    g.reads.push(quote! {
        #ident: ::fmi2::variables::Scalar::read(values, vars.#ident)
            .map_err(|e| ::std::format!("{} {e}", #fmi_name))?
    });
    g.reads_into.push(quote! {
        ::fmi2::variables::Scalar::read_into(&mut self.#ident, values, vars.#ident)
            .map_err(|e| ::std::format!("{} {e}", #fmi_name))?;
    });
    g.writes
        .push(quote!(::fmi2::variables::Scalar::write(&self.#ident, values, vars.#ident);));
    g.defaults.push(quote!(#ident: #default_elem));
    if p.has_range {
        g.checks.push(quote! {
            ::fmi2::variables::check_range(#fmi_name, &self.#ident, &#attrs)?;
        });
    }
}

/// `[T; N]`: `name[1]` .. `name[N]`.
fn array_code(p: &FieldParts, len: &Expr, g: &mut Generated) {
    let FieldParts {
        ident,
        fvis,
        local,
        fmi_name,
        elem_ty,
        start,
        attrs,
        handle,
        default_elem,
        fdoc,
        ..
    } = p;
    g.vars_fields
        .push(quote!(#[doc = #fdoc] #fvis #ident: [#handle; #len]));
    g.declares.push(quote! {
        let #local = {
            let __start = #start;
            let __names = ::fmi2::indexed(#fmi_name, #len);
            // `from_fn` calls in index order: value references follow the names.
            ::core::array::from_fn(|i| ::fmi2::variables::declare_element::<#elem_ty>(
                b, &__names[i], i + 1, __start.as_ref(), &#attrs))
        };
    });
    g.reads.push(quote! {
        #ident: {
            let mut __r = ::core::result::Result::Ok(());
            let __v = vars.#ident.map(|h| {
                ::fmi2::variables::Scalar::read(values, h).unwrap_or_else(|e| {
                    __r = ::core::result::Result::Err(::std::format!("{} {e}", #fmi_name));
                    <#elem_ty as ::fmi2::variables::Scalar>::default_start()
                })
            });
            __r?;
            __v
        }
    });
    elementwise_code(p, g);
    g.defaults
        .push(quote!(#ident: ::core::array::from_fn(|_| #default_elem)));
}

/// A `Vec<T>` of `count` elements named `names` (a list or a row-major matrix).
fn vec_code(p: &FieldParts, names: TokenStream2, count: TokenStream2, g: &mut Generated) {
    let FieldParts {
        ident,
        fvis,
        local,
        fmi_name,
        elem_ty,
        start,
        attrs,
        handle,
        default_elem,
        fdoc,
        ..
    } = p;
    g.vars_fields
        .push(quote!(#[doc = #fdoc] #fvis #ident: ::std::vec::Vec<#handle>));
    g.declares.push(quote! {
        let #local = {
            let __start = #start;
            #names
                .iter()
                .enumerate()
                .map(|(i, nm)| ::fmi2::variables::declare_element::<#elem_ty>(
                    b, nm, i + 1, __start.as_ref(), &#attrs))
                .collect::<::std::vec::Vec<_>>()
        };
    });
    g.reads.push(quote! {
        #ident: vars.#ident
            .iter()
            .map(|h| ::fmi2::variables::Scalar::read(values, *h))
            .collect::<::core::result::Result<::std::vec::Vec<_>, _>>()
            .map_err(|e| ::std::format!("{} {e}", #fmi_name))?
    });
    g.reads_into.push(quote! {
        self.#ident.resize(
            vars.#ident.len(),
            <#elem_ty as ::fmi2::variables::Scalar>::default_start(),
        );
    });
    elementwise_code(p, g);
    // Default knows no channel count: `n`-sized groups start empty.
    g.defaults.push(quote! {
        #ident: {
            #[allow(unused_variables)]
            let n: usize = 0;
            (0..#count).map(|_| #default_elem).collect()
        }
    });
}
fn expand(input: &DeriveInput) -> syn::Result<TokenStream2> {
    let name = &input.ident;
    let vis = &input.vis;
    let vars_name = format_ident!("{}Vars", name);
    let sa = parse_struct_attrs(&input.attrs)?;
    if !input.generics.params.is_empty() {
        return Err(Error::new(
            input.generics.span(),
            "Variables: generic structs are not supported (the channel count is the runtime `n`)",
        ));
    }
    let Data::Struct(data) = &input.data else {
        return Err(Error::new(input.span(), "Variables: only structs"));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(Error::new(input.span(), "Variables: only named fields"));
    };

    let mut g = Generated::default();
    for f in &fields.named {
        field(f, &sa, &mut g)?;
    }
    let Generated {
        vars_fields,
        declares,
        var_idents,
        reads,
        reads_into,
        writes,
        defaults,
        checks,
    } = g;

    let vars_doc =
        format!("Value references of the variables of [`{name}`], in declaration order.");
    let default_impl = if sa.default {
        quote! {
            impl ::core::default::Default for #name {
                fn default() -> Self {
                    #name { #(#defaults),* }
                }
            }
        }
    } else {
        quote!()
    };
    Ok(quote! {
        #[doc = #vars_doc]
        #[derive(Clone, Debug, PartialEq)]
        #vis struct #vars_name {
            #(#vars_fields,)*
        }

        impl ::fmi2::Variables for #name {
            type Vars = #vars_name;

            #[allow(unused_variables)]
            fn declare(b: &mut ::fmi2::SpecBuilder, n: usize) -> #vars_name {
                #(#declares)*
                #vars_name { #(#var_idents),* }
            }

            fn try_read(values: &::fmi2::Values, vars: &#vars_name)
                -> ::core::result::Result<Self, ::std::string::String> {
                ::core::result::Result::Ok(#name { #(#reads),* })
            }

            #[allow(unused_variables)]
            fn try_read_into(&mut self, values: &::fmi2::Values, vars: &#vars_name)
                -> ::core::result::Result<(), ::std::string::String> {
                #(#reads_into)*
                ::core::result::Result::Ok(())
            }

            #[allow(unused_variables)]
            fn write(&self, values: &mut ::fmi2::Values, vars: &#vars_name) {
                #(#writes)*
            }
        }

        impl #name {
            /// Checks every field against the `min`/`max` of its declaration (for users of the
            /// plain API; in an FMU the export layer checks at set time). The message names
            /// the variable.
            #[allow(dead_code)]
            pub fn check(&self) -> ::core::result::Result<(), ::std::string::String> {
                #(#checks)*
                ::core::result::Result::Ok(())
            }
        }

        #default_impl
    })
}

/// Derives `fmi2::StringEnum` for an enum of unit variants: each variant is one value of a
/// String variable, its text the variant's name in snake_case or `#[fmi(name = "...")]`. The
/// values (`VALUES`, in variant order), `parse` and `as_str` all come from this one list, and
/// so do the set-time refusal and the description of a variable of the enum.
#[proc_macro_derive(StringEnum, attributes(fmi))]
pub fn derive_string_enum(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as DeriveInput);
    match expand_string_enum(&input) {
        Ok(ts) => ts.into(),
        Err(e) => e.to_compile_error().into(),
    }
}

/// `QLearningMotor` → `q_learning_motor`.
fn snake_case(ident: &str) -> String {
    let mut out = String::new();
    for (i, c) in ident.chars().enumerate() {
        if c.is_uppercase() {
            if i > 0 {
                out.push('_');
            }
            out.extend(c.to_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

fn expand_string_enum(input: &DeriveInput) -> syn::Result<TokenStream2> {
    let name = &input.ident;
    let Data::Enum(data) = &input.data else {
        return Err(Error::new(input.span(), "StringEnum: only enums"));
    };
    if !input.generics.params.is_empty() {
        return Err(Error::new(input.generics.span(), "StringEnum: no generics"));
    }
    let mut idents = Vec::new();
    let mut texts = Vec::new();
    for v in &data.variants {
        if !matches!(v.fields, Fields::Unit) {
            return Err(Error::new(v.span(), "StringEnum: only unit variants"));
        }
        let mut text = None;
        for attr in v.attrs.iter().filter(|a| a.path().is_ident("fmi")) {
            attr.parse_nested_meta(|meta| {
                if meta.path.is_ident("name") {
                    let lit: LitStr = meta.value()?.parse()?;
                    text = Some(lit.value());
                    Ok(())
                } else {
                    Err(meta.error("expected `name = \"...\"`"))
                }
            })?;
        }
        let text = text.unwrap_or_else(|| snake_case(&v.ident.to_string()));
        if texts.contains(&text) {
            return Err(Error::new(
                v.span(),
                format!("StringEnum: \"{text}\" twice"),
            ));
        }
        idents.push(v.ident.clone());
        texts.push(text);
    }
    if idents.is_empty() {
        return Err(Error::new(input.span(), "StringEnum: no variants"));
    }
    Ok(quote! {
        impl ::fmi2::StringEnum for #name {
            const VALUES: &'static [&'static str] = &[#(#texts),*];

            fn as_str(&self) -> &'static str {
                match self {
                    #(#name::#idents => #texts,)*
                }
            }

            fn parse(s: &str) -> ::core::option::Option<Self> {
                match s {
                    #(#texts => ::core::option::Option::Some(#name::#idents),)*
                    _ => ::core::option::Option::None,
                }
            }
        }
    })
}
