package org.pddls.reasoning.cp.internal;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;

/**
 * The triples that describe one shape: its own, and those of the blank nodes and shapes it reaches (nested
 * property shapes, rules, conditions, lists, prefix declarations). Evaluating a shape over this graph, not the
 * whole knowledge base, runs exactly that shape's rules, so each fact is credited to the shape that made it.
 */
final class ShapeClosure {

  private static final String SH = "http://www.w3.org/ns/shacl#";
  private static final Set<String> SHAPE_LINKS = Set.of(
      SH + "property", SH + "node", SH + "rule", SH + "condition", SH + "and", SH + "or", SH + "xone",
      SH + "not", SH + "qualifiedValueShape", SH + "prefixes", SH + "sparql", SH + "declare",
      "http://www.w3.org/1999/02/22-rdf-syntax-ns#first", "http://www.w3.org/1999/02/22-rdf-syntax-ns#rest");
  private static final Pattern SERVICE = Pattern.compile("(?i)\\bSERVICE\\b");
  private static final Pattern JAVA = Pattern.compile("(?i)(?:^|[<\"'\\s])java:");
  private static final Pattern CODE_POINT_ESCAPE = Pattern.compile("\\\\u([0-9A-Fa-f]{4})|\\\\U([0-9A-Fa-f]{8})");
  private static final Set<String> QUERY_PROPERTIES =
      Set.of(SH + "construct", SH + "select", SH + "ask");

  private ShapeClosure() {}

  static Graph of(Graph data, Node shape) {
    Graph closure = GraphMemFactory.createDefaultGraph();
    Set<Node> seen = new HashSet<>();
    Deque<Node> todo = new ArrayDeque<>(List.of(shape));
    while (!todo.isEmpty()) {
      Node n = todo.pop();
      if (!seen.add(n)) {
        continue;
      }
      data.find(n, Node.ANY, Node.ANY).forEach(t -> {
        closure.add(t);
        Node o = t.getObject();
        if (o.isBlank() || (o.isURI() && SHAPE_LINKS.contains(t.getPredicate().getURI()))) {
          todo.push(o);
        }
      });
    }
    closure.getPrefixMapping().setNsPrefixes(data.getPrefixMapping());
    return closure;
  }

  /**
   * The first SPARQL text in the shape that mentions SERVICE, or null. TopBraid runs the shape's queries
   * itself, with no per-execution context we can set, so SERVICE is refused up front; a conservative textual
   * check, since the queries' prefixes come from sh:prefixes declarations.
   */
  static String firstServiceQuery(Graph closure) {
    for (String property : QUERY_PROPERTIES) {
      for (Triple t : closure.find(Node.ANY, org.apache.jena.graph.NodeFactory.createURI(property), Node.ANY)
          .toList()) {
        if (t.getObject().isLiteral() && SERVICE.matcher(unescaped(t.getObject().getLiteralLexicalForm())).find()) {
          return t.getObject().getLiteralLexicalForm();
        }
      }
    }
    return null;
  }

  /**
   * A {@code java:} IRI anywhere in the shape (a query's text, an {@code sh:declare} namespace, a node), or
   * null: ARQ loads the class such a function or property function names. Textual and conservative, like
   * {@link #firstServiceQuery}, since TopBraid expands the prefixes itself.
   */
  static String firstJavaReference(Graph closure) {
    for (Triple t : closure.find().toList()) {
      for (Node n : List.of(t.getPredicate(), t.getObject())) {
        String text = unescaped(n.isURI() ? n.getURI() : n.isLiteral() ? n.getLiteralLexicalForm() : "");
        Matcher m = JAVA.matcher(text);
        if (m.find()) {
          return text.substring(m.start(), Math.min(text.length(), m.start() + 80)).replace('\n', ' ');
        }
      }
    }
    return null;
  }

  /**
   * The text with SPARQL's code point escapes ({@code \\u006A}, {@code \\U0000006A}) decoded, as ARQ
   * decodes them anywhere in a query before parsing it, so that an escaped letter cannot hide a scheme.
   */
  static String unescaped(String text) {
    if (text.indexOf('\\') < 0) {
      return text;
    }
    Matcher m = CODE_POINT_ESCAPE.matcher(text);
    StringBuilder out = new StringBuilder();
    while (m.find()) {
      String hex = m.group(1) != null ? m.group(1) : m.group(2);
      int cp = Integer.parseInt(hex, 16);
      m.appendReplacement(out, Matcher.quoteReplacement(Character.isValidCodePoint(cp) ? Character.toString(cp) : ""));
    }
    m.appendTail(out);
    return out.toString();
  }

  static boolean hasRules(Graph closure, Node shape) {
    return closure.contains(shape, org.apache.jena.graph.NodeFactory.createURI(SH + "rule"), Node.ANY);
  }
}
