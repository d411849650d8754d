//! Tern's communication-link annotation on an `<ssd:Connection>` (type `org.tern.link`,
//! namespace `urn:tern:link:1`); see master/README.md "Communication links" and [`crate::link`].
//!
//! ```xml
//! <ssc:Annotation type="org.tern.link">
//!   <tern:Link xmlns:tern="urn:tern:link:1" delay="0.3" period="0.1" loss="0.05" seed="7" status="nbr_ok[1]">
//!     <tern:Switch time="20" on="false"/>
//!     <tern:Switch time="40" on="true"/>
//!   </tern:Link>
//! </ssc:Annotation>
//! ```

use super::xml;
use super::{Annotation, SspError};
use crate::link::LinkSpec;

/// Annotation type of a link.
pub const LINK_TYPE: &str = "org.tern.link";
/// Namespace of the `<Link>` element.
pub const LINK_NS: &str = "urn:tern:link:1";

/// The link declared by an `org.tern.link` annotation. `connection` (`a.y -> b.u`) is named
/// in messages, with the file, the line and the attribute.
pub fn parse_link(a: &Annotation, connection: &str) -> Result<LinkSpec, SspError> {
    // Re-parse the raw content on its own, inside a wrapper on the annotation's line that
    // declares the namespaces in scope there.
    let mut wrapper = String::from("<w");
    for (p, uri) in &a.namespaces {
        let uri = uri.replace('&', "&amp;").replace('"', "&quot;").replace('<', "&lt;");
        if p.is_empty() {
            wrapper.push_str(&format!(" xmlns=\"{uri}\""));
        } else {
            wrapper.push_str(&format!(" xmlns:{p}=\"{uri}\""));
        }
    }
    wrapper.push('>');
    wrapper.push_str(&a.content);
    wrapper.push_str("</w>");
    let line_of = |l: u32| a.line + l.saturating_sub(1);
    let err = |line: u32, el: Option<String>, m: String| {
        SspError::new(
            &a.file,
            Some(line_of(line)),
            el,
            format!("connection {connection}: {m}"),
        )
    };
    let root = xml::parse(&wrapper).map_err(|(l, m)| err(l, None, m))?;
    let links: Vec<&xml::Element> = root.children.iter().filter(|e| e.is(LINK_NS, "Link")).collect();
    let link = match links.as_slice() {
        [one] => *one,
        [] => {
            return Err(err(
                1,
                Some("<ssc:Annotation>".into()),
                format!("an {LINK_TYPE} annotation needs one <Link xmlns=\"{LINK_NS}\"> element"),
            ));
        }
        [_, second, ..] => {
            return Err(err(second.line, Some(second.tag()), "more than one <Link>".into()));
        }
    };
    let here = |e: &xml::Element, m: String| err(e.line, Some(e.tag()), m);
    for (k, _) in &link.attrs {
        if !["delay", "period", "loss", "seed", "status"].contains(&k.as_str()) {
            return Err(here(
                link,
                format!("unknown attribute '{k}' (known: delay, period, loss, seed, status)"),
            ));
        }
    }
    let number = |e: &xml::Element, name: &str| -> Result<Option<f64>, SspError> {
        match e.attr(name) {
            None => Ok(None),
            Some(v) => match v.trim().parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Some(x)),
                _ => Err(here(e, format!("attribute {name}=\"{v}\" is not a finite number"))),
            },
        }
    };
    let mut spec = LinkSpec {
        origin: format!("{}:{}", a.file.display(), line_of(link.line)),
        ..LinkSpec::default()
    };
    if let Some(d) = number(link, "delay")? {
        if d < 0.0 {
            return Err(here(link, format!("attribute delay=\"{d}\" must be >= 0 [s]")));
        }
        spec.delay = d;
    }
    if let Some(p) = number(link, "period")? {
        if p <= 0.0 {
            return Err(here(link, format!("attribute period=\"{p}\" must be > 0 [s]")));
        }
        spec.period = Some(p);
    }
    if let Some(p) = number(link, "loss")? {
        if !(0.0..=1.0).contains(&p) {
            return Err(here(
                link,
                format!("attribute loss=\"{p}\" must be a probability in [0, 1]"),
            ));
        }
        spec.loss = p;
    }
    if let Some(v) = link.attr("seed") {
        spec.seed = v.trim().parse::<u64>().map_err(|_| {
            here(
                link,
                format!("attribute seed=\"{v}\" is not an unsigned 64-bit integer"),
            )
        })?;
    }
    if let Some(v) = link.attr("status") {
        if v.trim().is_empty() {
            return Err(here(link, "attribute status is empty".into()));
        }
        spec.status = Some(v.trim().to_owned());
    }
    for child in &link.children {
        if !child.is(LINK_NS, "Switch") {
            return Err(here(child, "unknown element (a <Link> holds <Switch> elements)".into()));
        }
        let time = number(child, "time")?.ok_or_else(|| here(child, "attribute time is missing".into()))?;
        if time < 0.0 {
            return Err(here(child, format!("attribute time=\"{time}\" must be >= 0 [s]")));
        }
        let on = match child.attr("on").map(str::trim) {
            Some("true" | "1") => true,
            Some("false" | "0") => false,
            Some(v) => return Err(here(child, format!("attribute on=\"{v}\" is not true or false"))),
            None => return Err(here(child, "attribute on is missing".into())),
        };
        if let Some(&(last, _)) = spec.switches.last()
            && time <= last
        {
            return Err(here(
                child,
                format!("attribute time=\"{time}\": switch times must increase (previous {last})"),
            ));
        }
        spec.switches.push((time, on));
    }
    Ok(spec)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn ann(content: &str) -> Annotation {
        Annotation {
            ty: LINK_TYPE.into(),
            content: content.into(),
            namespaces: vec![("tern".into(), LINK_NS.into())],
            file: PathBuf::from("fleet.ssd"),
            line: 10,
        }
    }

    #[test]
    fn reads_every_attribute() {
        let s = parse_link(
            &ann(
                "\n  <tern:Link delay=\"0.3\" period=\"0.1\" loss=\"0.05\" seed=\"7\" status=\"nbr_ok[1]\">\n    \
                 <tern:Switch time=\"20\" on=\"false\"/><tern:Switch time=\"40\" on=\"true\"/>\n  </tern:Link>\n",
            ),
            "a.y -> b.u",
        )
        .unwrap();
        assert_eq!(s.delay, 0.3);
        assert_eq!(s.period, Some(0.1));
        assert_eq!(s.loss, 0.05);
        assert_eq!(s.seed, 7);
        assert_eq!(s.status.as_deref(), Some("nbr_ok[1]"));
        assert_eq!(s.switches, vec![(20.0, false), (40.0, true)]);
        assert_eq!(s.origin, "fleet.ssd:11");
    }

    #[test]
    fn bad_values_name_file_line_connection_and_attribute() {
        for (content, text) in [
            (
                "<tern:Link delay=\"-1\"/>",
                "fleet.ssd:10: <tern:Link>: connection a.y -> b.u: attribute delay=\"-1\"",
            ),
            (
                "\n<tern:Link loss=\"2\"/>",
                "fleet.ssd:11: <tern:Link>: connection a.y -> b.u: attribute loss=\"2\"",
            ),
            (
                "<tern:Link delay=\"x\"/>",
                "attribute delay=\"x\" is not a finite number",
            ),
            ("<tern:Link seed=\"-3\"/>", "attribute seed=\"-3\""),
            ("<tern:Link lag=\"1\"/>", "unknown attribute 'lag'"),
            (
                "<tern:Link><tern:Switch time=\"3\"/></tern:Link>",
                "attribute on is missing",
            ),
            (
                "<tern:Link><tern:Switch time=\"3\" on=\"false\"/>\n<tern:Switch time=\"2\" on=\"true\"/></tern:Link>",
                "fleet.ssd:11: <tern:Switch>: connection a.y -> b.u: attribute time=\"2\": switch times must increase",
            ),
            ("<Link/>", "needs one <Link"),
        ] {
            let e = parse_link(&ann(content), "a.y -> b.u").unwrap_err().to_string();
            assert!(e.contains(text), "{content}: {e}");
        }
    }
}
