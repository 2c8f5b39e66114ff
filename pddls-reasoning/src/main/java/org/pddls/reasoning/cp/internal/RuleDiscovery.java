package org.pddls.reasoning.cp.internal;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpVocabulary;
import org.pddls.reasoning.cp.RuleForm;
import org.pddls.reasoning.cp.RuleSites;

/** Reads {@code p pddls:establishedWith rule} statements; checks that a shape IRI names a shape. */
public final class RuleDiscovery {

  private static final Node ESTABLISHED_WITH = NodeFactory.createURI(CpVocabulary.ESTABLISHED_WITH);

  private RuleDiscovery() {}

  public static List<ConditionalRule> discover(Graph graph, ErrorHandler handler) {
    return discover(graph, handler, RuleSites.NONE);
  }

  /** @param sites where the statements are written, where their warnings go */
  public static List<ConditionalRule> discover(Graph graph, ErrorHandler handler, RuleSites sites) {
    List<Triple> statements = graph.find(Node.ANY, ESTABLISHED_WITH, Node.ANY).toList();
    // Graph order is not stable: sort so that rule numbers and evaluation order are.
    statements.sort(Comparator.comparing((Triple t) -> t.getSubject().toString())
        .thenComparing(t -> t.getObject().toString()));
    List<ConditionalRule> rules = new ArrayList<>();
    Map<String, Integer> sparqlCount = new HashMap<>();
    for (Triple t : statements) {
      Node p = t.getSubject();
      Node rule = t.getObject();
      if (!p.isURI()) {
        warn(handler, RuleSite.NONE, Codes.NOT_A_RULE, "pddls:establishedWith on " + p + ", not a predicate IRI: ignored",
            "state rules on the predicate's IRI");
        continue;
      }
      String predicate = p.getURI();
      RuleSite where = RuleSite.of(sites, predicate, rule);
      if (rule.isLiteral()) {
        if (isSparql(rule)) {
          int n = sparqlCount.merge(predicate, 1, Integer::sum);
          rules.add(new ConditionalRule(predicate, RuleForm.SPARQL, rule.getLiteralLexicalForm(), n));
        } else {
          warn(handler, where, Codes.NOT_A_RULE,
              "rule of <" + predicate + "> is a literal that is not SPARQL (" + describe(rule) + "): ignored",
              "tag a SPARQL query \"...\"@sparql or type it \"...\"^^<" + CpVocabulary.SPARQL_DATATYPE + ">");
        }
      } else if (!graph.contains(rule, Node.ANY, Node.ANY)) {
        String name = rule.isURI() ? rule.getURI() : rule.toString();
        String near = ShapeNames.closest(graph, name);
        warn(handler, where, Codes.MISSING_SHAPE,
            "rule of <" + predicate + "> names shape <" + name + ">, which does not exist: it establishes nothing",
            near == null ? "define the shape or fix its IRI" : "did you mean <" + near + ">?");
      } else {
        rules.add(new ConditionalRule(predicate, RuleForm.SHACL_SHAPE,
            rule.isURI() ? rule.getURI() : rule.getBlankNodeLabel(), 0));
      }
    }
    return List.copyOf(rules);
  }

  static boolean isSparql(Node literal) {
    String lang = literal.getLiteralLanguage();
    return CpVocabulary.SPARQL_LANGUAGE.equalsIgnoreCase(lang)
        || CpVocabulary.SPARQL_DATATYPE.equals(literal.getLiteralDatatypeURI());
  }

  private static String describe(Node literal) {
    String lang = literal.getLiteralLanguage();
    return lang.isEmpty() ? "datatype <" + literal.getLiteralDatatypeURI() + ">" : "language tag @" + lang;
  }

  private static void warn(ErrorHandler handler, RuleSite where, String code, String message, String hint) {
    handler.report(Diagnostic.warning(where.span(), code, message, hint));
  }

  /** Shapes the graph defines, for "did you mean". */
  static final class ShapeNames {
    private static final Set<String> SHAPE_MARKERS =
        Set.of("http://www.w3.org/ns/shacl#property", "http://www.w3.org/ns/shacl#rule",
            "http://www.w3.org/ns/shacl#targetClass", "http://www.w3.org/ns/shacl#targetNode",
            "http://www.w3.org/ns/shacl#sparql", "http://www.w3.org/ns/shacl#path");

    private ShapeNames() {}

    static String closest(Graph graph, String name) {
      Set<String> shapes = new TreeSet<>();
      graph.find(Node.ANY, RDF.type.asNode(), Node.ANY).forEach(t -> {
        String type = t.getObject().isURI() ? t.getObject().getURI() : "";
        if (type.equals("http://www.w3.org/ns/shacl#NodeShape")
            || type.equals("http://www.w3.org/ns/shacl#PropertyShape")) {
          addIri(shapes, t.getSubject());
        }
      });
      for (String marker : SHAPE_MARKERS) {
        graph.find(Node.ANY, NodeFactory.createURI(marker), Node.ANY).forEach(t -> addIri(shapes, t.getSubject()));
      }
      String best = null;
      int bestDistance = Math.max(2, name.length() / 8) + 1;
      for (String s : shapes) {
        int d = distance(name, s);
        if (d < bestDistance) {
          best = s;
          bestDistance = d;
        }
      }
      return best;
    }

    private static void addIri(Set<String> shapes, Node n) {
      if (n.isURI()) {
        shapes.add(n.getURI());
      }
    }

    /** Levenshtein distance; names are short IRIs. */
    static int distance(String a, String b) {
      int[] prev = new int[b.length() + 1];
      int[] cur = new int[b.length() + 1];
      for (int j = 0; j <= b.length(); j++) {
        prev[j] = j;
      }
      for (int i = 1; i <= a.length(); i++) {
        cur[0] = i;
        for (int j = 1; j <= b.length(); j++) {
          int cost = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
          cur[j] = Math.min(Math.min(cur[j - 1] + 1, prev[j] + 1), prev[j - 1] + cost);
        }
        int[] swap = prev;
        prev = cur;
        cur = swap;
      }
      return prev[b.length()];
    }
  }
}
