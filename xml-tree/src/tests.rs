use super::*;

fn err(text: &str) -> Error {
    match parse(text, "t.xml") {
        Ok(root) => panic!("accepted <{}>", root.name),
        Err(e) => e,
    }
}

fn nested(depth: usize) -> String {
    let mut s = String::with_capacity(depth * 7);
    for _ in 0..depth {
        s.push_str("<a>");
    }
    for _ in 0..depth {
        s.push_str("</a>");
    }
    s
}

#[test]
fn tree_attributes_text_lines_and_columns() {
    let doc = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a:Root x=\"1\" xmlns:a=\"u\">\n  \
               <a:Child name=\"c&amp;d\"/>\n  <b> 1 2 &amp; &#x41;<![CDATA[<z>]]> </b><é/><c/>\n</a:Root>\n";
    let root = parse(doc, "t.xml").unwrap();
    assert_eq!((root.local_name(), root.line, root.column), ("Root", 2, 1));
    assert_eq!(root.attr("x"), Some("1"));
    assert_eq!(root.attr("a"), None, "namespace declarations are not attributes");
    assert_eq!(root.children.len(), 4);
    let child = root.child("Child").unwrap();
    assert_eq!((child.attr("name"), child.line, child.column), (Some("c&d"), 3, 3));
    let b = root.child("b").unwrap();
    assert_eq!((b.text.as_str(), b.line, b.column), ("1 2 & A<z>", 4, 3));
    // Columns count characters, not bytes: `<é/>` is 4 characters, 5 bytes.
    assert_eq!(root.child("c").unwrap().column, 47);
    assert_eq!(root.text, "", "indentation is not text");
}

#[test]
fn lines_of_a_long_document_are_exact() {
    let mut doc = String::from("<r>\n");
    for i in 0..20_000 {
        doc.push_str(&format!("  <e i=\"{i}\">\n    <f/>\n  </e>\n"));
    }
    doc.push_str("</r>\n");
    let root = parse(&doc, "long.xml").unwrap();
    for (i, e) in root.children.iter().enumerate() {
        assert_eq!(e.line, 2 + 3 * i);
        assert_eq!(e.children[0].line, 3 + 3 * i);
    }
    let mut c = cursor::Cursor::new(b"a\nb\nc");
    assert_eq!(c.at(4), (3, 1));
    assert_eq!(c.at(2), (2, 1), "an earlier offset is counted again");
}

#[test]
fn descendants_in_document_order() {
    let root = parse("<r><a><b/><c><b/></c></a><b/></r>", "t.xml").unwrap();
    let names: Vec<&str> = root.descendants().map(|e| e.name.as_str()).collect();
    assert_eq!(names, ["a", "b", "c", "b", "b"]);
    assert_eq!(root.descendants_named("b").count(), 3);
}

#[test]
fn three_hundred_thousand_nested_elements_are_an_error_not_a_crash() {
    let doc = format!("<?xml version=\"1.0\"?>\n<root>\n{}</root>", nested(300_000));
    let e = err(&doc);
    assert_eq!(e.kind, ErrorKind::TooDeep);
    assert_eq!((e.file.as_str(), e.line), ("t.xml", 3));
    assert!(
        e.to_string()
            .starts_with("t.xml:3: <a> is nested 257 elements deep, more than the limit of 256"),
        "{e}"
    );
    assert!(matches!(
        check(&doc, "t.xml", &Limits::default()),
        Err(Error { kind: ErrorKind::TooDeep, .. })
    ));
}

#[test]
fn the_depth_limit_is_exact_and_can_be_raised() {
    assert!(parse(&nested(DEFAULT_MAX_DEPTH), "t.xml").is_ok());
    assert_eq!(err(&nested(DEFAULT_MAX_DEPTH + 1)).kind, ErrorKind::TooDeep);
    let tight = Limits { max_depth: 2, ..Limits::default() };
    assert!(parse_with("<a><b/></a>", "t.xml", &tight).is_ok());
    assert!(parse_with("<a><b><c/></b></a>", "t.xml", &tight).is_err());
    // Neither reading nor dropping recurses: a 300,000-deep tree is built and freed on a
    // test thread's stack.
    let deep = Limits { max_depth: 1_000_000, ..Limits::default() };
    let root = parse_with(&nested(300_000), "t.xml", &deep).unwrap();
    assert_eq!(root.descendants().count(), 299_999);
    drop(root);
}

#[test]
fn a_million_children_or_a_million_deep_chain_drop_without_recursion() {
    let mut root = Element::new("r", 1, 1);
    root.children = (0..1_000_000).map(|i| Element::new("s", i + 2, 1)).collect();
    drop(root);
    let mut chain = Element::default();
    for _ in 0..1_000_000 {
        let mut parent = Element::new("a", 1, 1);
        parent.children.push(chain);
        chain = parent;
    }
    assert_eq!(chain.descendants().count(), 1_000_000);
    drop(chain);
}

#[test]
fn byte_order_marks() {
    let root = parse("\u{feff}<a x=\"é\">\n<b/></a>", "bom.xml").unwrap();
    assert_eq!((root.line, root.column, root.children[0].line), (1, 1, 2));
    assert!(parse("\u{feff} ", "bom.xml").is_err());
    let root =
        parse_bytes(b"\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<a/>", "bom.xml", &Limits::default());
    assert_eq!(root.unwrap().line, 2);
    let e = parse_bytes(b"\xFF\xFE<\0a\0/\0>\0", "w.xml", &Limits::default()).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Encoding);
    let e = parse_bytes(b"<a>\n\n<b x=\"\xC3\"/></a>", "bad.xml", &Limits::default()).unwrap_err();
    assert_eq!((e.kind, e.line, e.column), (ErrorKind::Encoding, 3, 7), "{e}");
}

#[test]
fn xml_declaration() {
    let e = err("<?xml version=\"1.0\" encoding=\"UTF-16\"?><a/>");
    assert_eq!(e.kind, ErrorKind::Encoding, "{e}");
    assert!(parse("<?xml version=\"1.0\" encoding=\"us-ascii\"?>\n<a/>", "t.xml").is_ok());
    let e = err("<a>\n<?xml version=\"1.0\"?></a>");
    assert_eq!(e.line, 2, "{e}");
    assert!(e.message.contains("declaration"), "{e}");
}

#[test]
fn documents_larger_than_the_limit_are_refused() {
    let small = Limits { max_bytes: 16, ..Limits::default() };
    assert!(parse_with("<a>0123456789</a>", "t.xml", &small).is_err());
    assert!(parse_with("<a>012345678</a>", "t.xml", &small).is_ok());
    let e = parse_bytes(b"<a>0123456789</a>", "t.xml", &small).unwrap_err();
    assert_eq!(e.kind, ErrorKind::TooLarge);
    assert!(e.to_string().contains("more than the limit of 16 bytes"), "{e}");
    let path = std::env::temp_dir().join(format!("xml-tree-{}.xml", std::process::id()));
    std::fs::write(&path, "<a>0123456789012345678901234567890</a>").unwrap();
    let read = read_file(&path, &small);
    let ok = read_file(&path, &Limits::default());
    std::fs::remove_file(&path).unwrap();
    assert_eq!(read.unwrap_err().kind(), std::io::ErrorKind::InvalidData);
    assert_eq!(ok.unwrap().len(), 38);
}

#[test]
fn malformed_documents_report_file_line_and_reason() {
    let e = err("<a>\n<b>\n</c>\n</a>\n");
    assert_eq!((e.kind, e.line), (ErrorKind::Syntax, 3), "{e}");
    assert!(e.to_string().starts_with("t.xml:3: malformed XML: "), "{e}");
    assert!(e.message.contains("</c>") && e.message.contains("<b> opened at line 2"), "{e}");
    let e = err("<a>\n<b x=\"1\">\n");
    assert_eq!(e.line, 2, "{e}");
    assert!(e.message.contains("<b> is never closed"), "{e}");
    for (doc, line, what) in [
        ("", 1, "no root element"),
        ("<a/>\n<b/>", 2, "content after the root element: <b>"),
        ("<a/>\n x", 2, "text outside the root element"),
        ("<a>\n&nope;</a>", 2, "unknown entity &nope;"),
        ("<a>\n<b x=\"1\" x=\"2\"/></a>", 2, "bad attribute in <b>"),
        ("<a>\n</a></a>", 2, "malformed XML"),
    ] {
        let e = err(doc);
        assert_eq!(e.line, line, "{doc:?}: {e}");
        assert!(e.message.contains(what), "{doc:?}: {e}");
        let c = check(doc, "t.xml", &Limits::default()).unwrap_err();
        assert_eq!((c.line, c.kind), (e.line, e.kind), "{doc:?}: {c}");
    }
}

/// `read_file` on `path` in a thread: its result, or None if it did not return within 5 s.
fn read_within_5s(path: &std::path::Path) -> Option<std::io::Result<Vec<u8>>> {
    let (tx, rx) = std::sync::mpsc::channel();
    let path = path.to_path_buf();
    std::thread::spawn(move || tx.send(read_file(&path, &Limits::default())));
    rx.recv_timeout(std::time::Duration::from_secs(5)).ok()
}

#[test]
fn fifos_devices_and_directories_are_refused_without_blocking() {
    let dir = std::env::temp_dir().join(format!("xml-tree-special-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("model.osim");
    let st = std::process::Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(st.success(), "mkfifo");
    let cases = [
        (fifo.as_path(), "a FIFO (named pipe)"),
        (Path::new("/dev/null"), "a character device"),
        (dir.as_path(), "a directory"),
    ];
    for (path, what) in cases {
        let got = read_within_5s(path);
        let e = got.unwrap_or_else(|| panic!("{} blocked", path.display())).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput, "{}: {e}", path.display());
        assert!(e.to_string().contains(&format!("not a regular file but {what}")), "{e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_nonblocking_open_reads_regular_files_whole() {
    let path = std::env::temp_dir().join(format!("xml-tree-regular-{}.xml", std::process::id()));
    let text = format!("<a>{}</a>", "x".repeat(1 << 20));
    std::fs::write(&path, &text).unwrap();
    let got = read_within_5s(&path).expect("a regular file is read at once");
    std::fs::remove_file(&path).unwrap();
    assert_eq!(got.unwrap(), text.as_bytes());
}

/// Every element of `root`'s subtree, as (name, attributes, text, line, column, children).
type Shape = Vec<(String, Vec<(String, String)>, String, usize, usize, usize)>;

fn element_shape(root: &Element) -> Shape {
    let all = std::iter::once(root).chain(root.descendants());
    all.map(|e| {
        (e.name.clone(), e.attrs.clone(), e.text.clone(), e.line, e.column, e.children.len())
    })
    .collect()
}

fn node_shape(root: Node<'_>) -> Shape {
    let all = std::iter::once(root).chain(root.descendants());
    all.map(|n| {
        let attrs = n.attrs().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        (n.name().into(), attrs, n.text().into(), n.line(), n.column(), n.children().count())
    })
    .collect()
}

#[test]
fn a_document_reads_what_the_element_tree_reads() {
    let text = "<?xml version=\"1.0\"?>\n<r:R a=\"1\" xmlns:r=\"u\">\n <x n=\"p&lt;q\" m='&#x41;'>  t1 <y/> t2 &amp; </x>\n\
                <x/><!-- c --><z><![CDATA[ <k> ]]><w v=\"é\"/></z>\n</r:R>\n";
    let doc = Document::parse(text, "t.xml", &Limits::default()).unwrap();
    let root = doc.root();
    assert_eq!(node_shape(root), element_shape(&parse(text, "t.xml").unwrap()));
    let x = root.child("x").unwrap();
    assert_eq!((x.attr("n"), x.attr("m"), x.text()), (Some("p<q"), Some("A"), "t1  t2 &"));
    assert_eq!(root.attr("r"), None, "namespace declarations are not attributes");
    assert_eq!(root.children_named("x").count(), 2);
    assert_eq!(root.descendants_named("w").next().unwrap().attr("v"), Some("é"));
    // Names and plain values are the document's own text, not copies.
    let inside = |s: &str| text.as_bytes().as_ptr_range().contains(&s.as_ptr());
    assert!(inside(x.name()) && inside(root.attr("a").unwrap()));
    assert_eq!(format!("{x:?}"), "<x> at line 3");
}

#[test]
fn a_document_of_bytes_is_checked_as_the_element_tree_is() {
    let limits = Limits::default();
    let parse_doc =
        |b: &[u8]| Document::parse_bytes(b, "t.xml", &limits).map(|d| node_shape(d.root()));
    let parse_el = |b: &[u8]| parse_bytes(b, "t.xml", &limits).map(|e| element_shape(&e));
    for bytes in [
        &b"\xEF\xBB\xBF<a>\n<b c=\"d\"/></a>"[..],
        b"\xFF\xFE<a/>",
        b"<a>\n\xC3</a>",
        b"<a>\n<b></a>",
        b"<a>\n<b x=\"1\" x=\"2\"/></a>",
        b"<a/><b/>",
        b"",
    ] {
        assert_eq!(parse_doc(bytes), parse_el(bytes), "{}", String::from_utf8_lossy(bytes));
    }
    // A repeated attribute is reported as quick-xml's own check reports it, at its offset in
    // the tag and the first one's.
    let e = parse_doc(b"<a>\n<b  x=\"1\" y=\"3\" x=\"2\"/></a>").unwrap_err();
    let expected = "malformed XML: bad attribute in <b>: position 15: duplicated attribute, \
                    previous declaration at position 3";
    assert_eq!((e.line, e.message.as_str()), (2, expected));
}

#[test]
fn a_deep_document_converts_to_an_element_tree_without_recursion() {
    let limits = Limits { max_depth: 400_000, ..Limits::default() };
    let text = nested(300_000);
    let doc = Document::parse(&text, "deep.xml", &limits).unwrap();
    assert_eq!(doc.root().descendants().count(), 299_999);
    let root = doc.root().to_element();
    let mut depth = 1;
    let mut el = &root;
    while let Some(c) = el.children.first() {
        (el, depth) = (c, depth + 1);
    }
    assert_eq!(depth, 300_000);
}
