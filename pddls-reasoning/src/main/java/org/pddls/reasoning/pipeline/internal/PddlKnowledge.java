package org.pddls.reasoning.pipeline.internal;

import org.pddls.reasoning.PddlTriples;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Term;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypeHierarchy;
import org.pddls.core.model.TypedName;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.cp.PredicateSignature;

/**
 * What a PDDLS domain and problem contribute to the pipeline, in the knowledge's vocabulary (the IRIs their
 * contexts give): the problem's objects and initial facts as assertions, and the signatures of the
 * domain's predicates. Names without an IRI contribute nothing (they are not linked). Immutable.
 *
 * <ul>
 *   <li>each object or constant with an IRI: {@code o rdf:type owl:NamedIndividual}, and {@code o rdf:type
 *       T} when its type has an IRI;
 *   <li>each positive init fact whose predicate and arguments have IRIs: {@code a rdf:type P} (unary), {@code
 *       a P b} (binary); 0-ary and n-ary facts, negative facts and fluents are not asserted (RDF has no
 *       triple for them, and PDDL's closed-world negation is no OWL negation);
 *   <li>a signature per predicate with an IRI: its arity, and as candidates per argument position the
 *       objects and constants whose type fits the parameter's type (sub-types included), for pair shapes.
 * </ul>
 *
 * @param facts the assertions (read-only)
 * @param signatures of the domain's linked predicates
 * @param individuals the IRIs of the linked objects and constants
 */
public record PddlKnowledge(Graph facts, List<PredicateSignature> signatures, Set<String> individuals) {

  public PddlKnowledge {
    facts = new GraphReadOnly(facts);
    signatures = List.copyOf(signatures);
    individuals = Set.copyOf(individuals);
  }

  /** @param problem null for a domain alone (its constants only) */
  public static PddlKnowledge of(Domain domain, Problem problem, LinkedNames names) {
    Graph g = GraphMemFactory.createGraphMem2Basic();
    List<TypedName> things = new ArrayList<>(domain.constants());
    if (problem != null) {
      things.addAll(problem.objects());
    }
    Map<String, Type> typeOf = new HashMap<>();
    Set<String> individuals = new LinkedHashSet<>();
    for (TypedName t : things) {
      List<String> types = t.hasType() ? t.type().names() : List.of("object");
      typeOf.put(PddlNames.key(t.name()), t.type());
      Optional<String> iri = objectIri(names, t.name());
      if (iri.isEmpty()) {
        continue;
      }
      individuals.add(iri.get());
      Node o = NodeFactory.createURI(iri.get());
      g.add(Triple.create(o, RDF.type.asNode(), OWL.NamedIndividual.asNode()));
      for (String type : types) {
        names.iriOf(SymbolKind.TYPE, type)
            .ifPresent(c -> g.add(Triple.create(o, RDF.type.asNode(), NodeFactory.createURI(c))));
      }
    }
    if (problem != null) {
      for (InitElement e : problem.init()) {
        if (e instanceof Atom a) {
          tripleOf(a, names).ifPresent(g::add);
        }
      }
    }
    TypeHierarchy hierarchy = TypeHierarchy.of(domain);
    List<PredicateSignature> signatures = new ArrayList<>();
    for (PredicateDeclaration p : domain.predicates()) {
      Optional<String> iri = names.iriOf(SymbolKind.PREDICATE, p.name());
      if (iri.isEmpty()) {
        continue;
      }
      List<List<Node>> candidates = new ArrayList<>();
      for (TypedName param : p.parameters()) {
        List<Node> fit = new ArrayList<>();
        for (TypedName t : things) {
          if (hierarchy.fits(typeOf.get(PddlNames.key(t.name())), param.type())) {
            objectIri(names, t.name()).ifPresent(i -> fit.add(NodeFactory.createURI(i)));
          }
        }
        candidates.add(fit);
      }
      signatures.add(candidates.isEmpty()
          ? PredicateSignature.of(iri.get(), 0)
          : PredicateSignature.withCandidates(iri.get(), candidates));
    }
    return new PddlKnowledge(g, signatures, individuals);
  }

  public static Optional<Triple> tripleOf(Atom atom, LinkedNames names) {
    return PddlTriples.tripleOf(atom, names);
  }

  public static Optional<String> objectIri(LinkedNames names, String name) {
    return PddlTriples.objectIri(names, name);
  }

}
