package org.pddls.reasoning.owl.internal.structural;

import static org.pddls.reasoning.owl.internal.structural.Vocabulary.FIRST;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.HAS_SELF;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.HAS_VALUE;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.NIL;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.ON_PROPERTY;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.REST;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.TOP_OBJECT_PROPERTY;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.own;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.XSD;

/**
 * The two blank-node structures of the fragment, read while {@link FragmentScan} goes through the triples and
 * checked whole at the end: a restriction {@code [ a owl:Restriction ; owl:onProperty p ; owl:hasValue v ]}
 * or {@code [ ... owl:hasSelf true ]}, used once as a named class's superclass or equivalent; and the list of
 * a property chain. Each blank node must be that structure and nothing else (no other triple about it, no
 * second use), or the knowledge leaves the fragment. Then the rules and the OWL 2 DL restrictions that the
 * fragment keeps are checked: no functional or self restriction on a property that is not simple, no chain
 * that reaches its own property.
 */
final class BlankStructures {

  private static final class Restriction {
    boolean typed;
    Node property;
    Node value;
    boolean self;
    int parts;
    Node owner;
    boolean equivalent;
    int uses;
  }

  private final Signature sig;
  private final Map<Node, Restriction> restrictions = new LinkedHashMap<>();
  private final Map<Node, Node> chains = new LinkedHashMap<>();

  BlankStructures(Signature sig) {
    this.sig = sig;
  }

  boolean typed(Node b) {
    Restriction r = restriction(b);
    boolean first = !r.typed;
    r.typed = true;
    return first;
  }

  boolean part(Node b, Node p, Node o) {
    Restriction r = restriction(b);
    r.parts++;
    if (p.equals(ON_PROPERTY)) {
      r.property = o;
      return own(o);
    }
    if (p.equals(HAS_VALUE)) {
      r.value = o;
      return own(o);
    }
    r.self = o.isLiteral() && XSD.xboolean.getURI().equals(o.getLiteralDatatypeURI())
        && o.getLiteralLexicalForm().equals("true");
    return r.self;
  }

  boolean use(Node b, Node owner, boolean equivalent) {
    Restriction r = restriction(b);
    r.uses++;
    r.owner = owner;
    r.equivalent = equivalent;
    return r.uses == 1;
  }

  boolean chain(Node property, Node head) {
    return chains.putIfAbsent(head, property) == null;
  }

  /** Null when every structure is whole and the rules keep OWL 2 DL's restrictions, else why not. */
  String finish(Graph graph) {
    for (Map.Entry<Node, Restriction> e : restrictions.entrySet()) {
      String why = restriction(graph, e.getKey(), e.getValue());
      if (why != null) {
        return why;
      }
    }
    for (Map.Entry<Node, Node> e : chains.entrySet()) {
      String why = chain(graph, e.getValue(), e.getKey());
      if (why != null) {
        return why;
      }
    }
    return restrictionsOfOwl2Dl();
  }

  private String restriction(Graph graph, Node b, Restriction r) {
    boolean whole = r.typed && r.uses == 1 && r.parts == 2 && r.property != null && (r.value != null ^ r.self)
        && sig.propertyKind(r.property) == Kind.OBJECT_PROPERTY
        && graph.find(b, Node.ANY, Node.ANY).toList().size() == 3
        && graph.find(Node.ANY, Node.ANY, b).toList().size() == 1;
    if (!whole) {
      return "a restriction other than one owl:hasValue or owl:hasSelf on a declared object property, used once";
    }
    sig.mention(r.owner, r.property, r.value == null ? r.property : r.value);
    if (r.value != null) {
      sig.kind(r.value, Kind.INDIVIDUAL);
      sig.rules.value(r.owner, r.property, r.value, true, r.equivalent);
    } else {
      sig.rules.self(r.owner, r.property, true, r.equivalent);
    }
    return null;
  }

  private String chain(Graph graph, Node property, Node head) {
    List<Node> links = new ArrayList<>();
    Set<Node> seen = new HashSet<>();
    for (Node n = head; !n.equals(NIL); ) {
      if (!n.isBlank() || !seen.add(n) || graph.find(n, Node.ANY, Node.ANY).toList().size() != 2
          || graph.find(Node.ANY, Node.ANY, n).toList().size() != 1) {
        return "a property chain that is not a plain RDF list";
      }
      List<Triple> first = graph.find(n, FIRST, Node.ANY).toList();
      List<Triple> rest = graph.find(n, REST, Node.ANY).toList();
      if (first.size() != 1 || rest.size() != 1) {
        return "a property chain that is not a plain RDF list";
      }
      Node link = first.get(0).getObject();
      if (!link.equals(TOP_OBJECT_PROPERTY)
          && !(own(link) && sig.propertyKind(link) == Kind.OBJECT_PROPERTY)) {
        return "a property chain with a link other than a declared object property or owl:topObjectProperty";
      }
      sig.mention(link);
      links.add(link);
      n = rest.get(0).getObject();
    }
    if (links.size() < 2 || links.get(0).equals(TOP_OBJECT_PROPERTY)
        || links.get(links.size() - 1).equals(TOP_OBJECT_PROPERTY)) {
      return "a property chain of fewer than two links, or one that starts or ends with owl:topObjectProperty";
    }
    sig.rules.chain(property, links);
    return null;
  }

  /** Kept strictly: HermiT is left what the OWL API's profile check would have a say about. */
  private String restrictionsOfOwl2Dl() {
    Rules rules = sig.rules;
    Set<Node> nonSimple = rules.nonSimple();
    for (Node p : rules.functional) {
      if (nonSimple.contains(p)) {
        return "a functional property that is not simple: <" + p.getURI() + ">";
      }
    }
    for (Set<Node> ps : rules.selfOfClass.values()) {
      for (Node p : ps) {
        if (nonSimple.contains(p)) {
          return "a self restriction on a property that is not simple: <" + p.getURI() + ">";
        }
      }
    }
    for (Node p : rules.classesOfSelf.keySet()) {
      if (nonSimple.contains(p)) {
        return "a self restriction on a property that is not simple: <" + p.getURI() + ">";
      }
    }
    for (Rules.Chain c : rules.chains) {
      if (rules.transitive.contains(c.property()) || rules.linksOf.containsKey(c.property())) {
        return "a chain whose property is transitive or a link of a chain: <" + c.property().getURI() + ">";
      }
      for (Node link : c.links()) {
        if (above(link).contains(c.property())) {
          return "a chain whose property is above one of its links: <" + c.property().getURI() + ">";
        }
      }
    }
    return null;
  }

  /** {@code p} and the properties above it, through sub-properties and inverses. */
  private Set<Node> above(Node p) {
    Set<Node> out = new HashSet<>();
    List<Node> todo = new ArrayList<>(List.of(p));
    while (!todo.isEmpty()) {
      Node n = todo.remove(todo.size() - 1);
      if (out.add(n)) {
        todo.addAll(sig.rules.superProperties.getOrDefault(n, Set.of()));
        todo.addAll(sig.rules.inverses.getOrDefault(n, Set.of()));
      }
    }
    return out;
  }

  private Restriction restriction(Node b) {
    return restrictions.computeIfAbsent(b, k -> new Restriction());
  }
}
