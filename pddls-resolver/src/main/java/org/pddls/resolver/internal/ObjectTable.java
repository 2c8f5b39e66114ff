package org.pddls.resolver.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.vocabulary.OWL;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.TypedName;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.PddlTriples;
import org.pddls.resolver.Unification;

/**
 * The domain's constants and the problem's objects that have IRIs, in declaration order (constants first):
 * which name an IRI is written as in the output. Names bound to one IRI, or to IRIs the reasoning found
 * {@code owl:sameAs}, are written as the first of them.
 */
final class ObjectTable {

  private final LinkedNames names;
  /** Declared name → IRI, in order. */
  private final Map<String, String> iriOf = new LinkedHashMap<>();
  private final Map<String, String> nameOf = new HashMap<>();

  private ObjectTable(LinkedNames names) {
    this.names = names;
  }

  static ObjectTable of(Domain domain, Problem problem, LinkedNames names) {
    ObjectTable t = new ObjectTable(names);
    List<TypedName> all = new ArrayList<>(domain.constants());
    all.addAll(problem.objects());
    for (TypedName o : all) {
      PddlTriples.objectIri(names, o.name()).ifPresent(i -> {
        t.iriOf.putIfAbsent(o.name(), i);
        t.nameOf.putIfAbsent(i, o.name());
      });
    }
    return t;
  }

  Optional<String> predicateIri(String predicate) {
    return names.iriOf(SymbolKind.PREDICATE, predicate);
  }

  /** The declared name first bound to {@code iri}, or null if no object or constant is. */
  String nameOf(String iri) {
    return nameOf.get(iri);
  }

  /** Groups names by IRI and sameAs, reports each group of several names, returns the renaming. */
  Renaming unify(Graph graph, List<Unification> report) {
    Equivalences same = new Equivalences();
    for (String iri : new LinkedHashSet<>(iriOf.values())) {
      graph.find(ReasonNodes.uri(iri), OWL.sameAs.asNode(), Node.ANY).forEachRemaining(t -> {
        if (t.getObject().isURI() && nameOf.containsKey(t.getObject().getURI())) {
          same.union(iri, t.getObject().getURI(), "owl:sameAs");
        }
      });
    }
    Map<String, List<String>> groups = new LinkedHashMap<>();
    Map<String, Set<String>> iris = new LinkedHashMap<>();
    iriOf.forEach((name, iri) -> {
      String c = same.canonical(iri);
      groups.computeIfAbsent(c, k -> new ArrayList<>()).add(name);
      iris.computeIfAbsent(c, k -> new LinkedHashSet<>()).add(iri);
    });
    Renaming r = new Renaming();
    groups.forEach((c, members) -> {
      if (members.size() > 1) {
        String first = members.get(0);
        members.forEach(m -> r.put(SymbolKind.OBJECT, m, first));
        List<String> distinctIris = List.copyOf(iris.get(c));
        distinctIris.forEach(i -> nameOf.put(i, first));
        report.add(new Unification("object", first, members, distinctIris,
            distinctIris.size() == 1 ? "same IRI" : "owl:sameAs"));
      }
    });
    return r;
  }
}
