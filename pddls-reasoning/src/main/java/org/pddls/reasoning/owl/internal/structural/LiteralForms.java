package org.pddls.reasoning.owl.internal.structural;

import java.util.Map;
import java.util.regex.Pattern;
import org.apache.jena.graph.Node;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.XSD;

/**
 * The literals the structural fragment admits: strings, language-tagged strings, the common numeric and
 * boolean types and {@code xsd:anyURI}, each in its lexical space by a pattern stricter than XML Schema's (no
 * surrounding white space, no special values). An ill-typed data value makes the knowledge inconsistent for HermiT, and an
 * unknown datatype is an OWL 2 DL violation, so any other literal leaves the fragment and goes to HermiT.
 */
final class LiteralForms {

  private static final Pattern ANY = Pattern.compile("(?s).*");
  private static final Pattern INTEGER = Pattern.compile("[+-]?[0-9]+");
  private static final Pattern DECIMAL = Pattern.compile("[+-]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)");
  private static final Pattern DOUBLE = Pattern.compile("[+-]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)([eE][+-]?[0-9]{1,2})?");
  private static final Pattern BOOLEAN = Pattern.compile("true|false|1|0");
  /** An absolute IRI without spaces or the characters RFC 3987 excludes. */
  private static final Pattern ANY_URI = Pattern.compile("[A-Za-z][A-Za-z0-9+.-]*:[^\\s<>\"{}|\\\\^`]*");

  private static final Map<String, Pattern> FORMS = Map.of(
      XSD.xstring.getURI(), ANY,
      RDF.langString.getURI(), ANY,
      XSD.integer.getURI(), INTEGER,
      XSD.decimal.getURI(), DECIMAL,
      XSD.xdouble.getURI(), DOUBLE,
      XSD.xboolean.getURI(), BOOLEAN,
      XSD.anyURI.getURI(), ANY_URI);

  private LiteralForms() {}

  /** Whether {@code literal} is of an admitted datatype and in its lexical space. */
  static boolean admitted(Node literal) {
    String lang = literal.getLiteralLanguage();
    if (lang != null && !lang.isEmpty()) {
      return true;
    }
    String datatype = literal.getLiteralDatatypeURI();
    Pattern form = FORMS.get(datatype == null ? XSD.xstring.getURI() : datatype);
    return form != null && form.matcher(literal.getLiteralLexicalForm()).matches();
  }
}
