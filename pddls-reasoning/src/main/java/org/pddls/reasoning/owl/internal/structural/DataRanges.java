package org.pddls.reasoning.owl.internal.structural;

import java.util.Set;
import org.apache.jena.graph.Node;
import org.apache.jena.vocabulary.XSD;

/**
 * The data ranges the fragment admits ({@code rdfs:Literal} and the datatypes of {@link LiteralForms} but the
 * language-tagged strings) and when a literal lies in one without datatype reasoning: its datatype is the
 * range, or an integer in the decimals. Anything else is for HermiT to decide.
 */
final class DataRanges {

  static final Set<String> ADMITTED = Set.of(Vocabulary.LITERAL.getURI(), XSD.xstring.getURI(),
      XSD.integer.getURI(), XSD.decimal.getURI(), XSD.xdouble.getURI(), XSD.xboolean.getURI(), XSD.anyURI.getURI());

  private DataRanges() {}

  static boolean admitted(Node range) {
    return range.isURI() && ADMITTED.contains(range.getURI());
  }

  static boolean holds(Node range, Node literal) {
    if (range.equals(Vocabulary.LITERAL)) {
      return true;
    }
    String lang = literal.getLiteralLanguage();
    if (lang != null && !lang.isEmpty()) {
      return false;
    }
    String datatype = literal.getLiteralDatatypeURI();
    return range.getURI().equals(datatype)
        || (range.getURI().equals(XSD.decimal.getURI()) && XSD.integer.getURI().equals(datatype));
  }
}
