package org.pddls.repository.internal;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.sparql.algebra.Algebra;
import org.apache.jena.sparql.algebra.OpVisitorBase;
import org.apache.jena.sparql.algebra.OpWalker;
import org.apache.jena.sparql.algebra.op.OpBGP;
import org.apache.jena.sparql.algebra.op.OpPath;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDFS;
import org.pddls.reasoning.cp.CpVocabulary;

/**
 * The knowledge's say on what a needed predicate needs, and on which types an object has: predicates closed
 * under {@code owl:equivalentProperty}, {@code owl:equivalentClass} (a unary predicate is a class), the
 * sub-properties and sub-classes that entail them, and the IRIs the bodies of their conditional predicates
 * mention; types closed upward under {@code rdfs:subClassOf}, {@code owl:equivalentClass} and the domains'
 * declared subtypes.
 */
public final class KnowledgeClosure {

  private static final Node ESTABLISHED_WITH = RepoVocabulary.uri(CpVocabulary.ESTABLISHED_WITH);

  private final Graph knowledge;

  public KnowledgeClosure(Graph knowledge) {
    this.knowledge = knowledge;
  }

  /** Every predicate whose facts the knowledge lets contribute to {@code needed}, {@code needed} included. */
  public Set<String> needed(Set<String> needed) {
    Set<String> out = new LinkedHashSet<>(needed);
    Deque<String> work = new ArrayDeque<>(needed);
    while (!work.isEmpty()) {
      Node p = RepoVocabulary.uri(work.pop());
      Set<Node> more = new HashSet<>();
      objects(p, OWL2.equivalentProperty.asNode(), more);
      subjects(OWL2.equivalentProperty.asNode(), p, more);
      objects(p, OWL2.equivalentClass.asNode(), more);
      subjects(OWL2.equivalentClass.asNode(), p, more);
      subjects(RDFS.subPropertyOf.asNode(), p, more);
      subjects(RDFS.subClassOf.asNode(), p, more);
      knowledge.find(p, ESTABLISHED_WITH, Node.ANY).forEachRemaining(t -> ruleBody(t.getObject(), more));
      for (Node n : more) {
        if (n.isURI() && out.add(n.getURI())) {
          work.push(n.getURI());
        }
      }
    }
    return out;
  }

  /** {@code types} with every supertype the knowledge or the declared subtypes give. */
  public Set<String> supertypes(Set<String> types, Graph declaredSubtypes) {
    Set<String> out = new LinkedHashSet<>(types);
    Deque<String> work = new ArrayDeque<>(types);
    while (!work.isEmpty()) {
      Node t = RepoVocabulary.uri(work.pop());
      Set<Node> more = new HashSet<>();
      objects(t, RDFS.subClassOf.asNode(), more);
      objects(t, OWL2.equivalentClass.asNode(), more);
      subjects(OWL2.equivalentClass.asNode(), t, more);
      declaredSubtypes.find(t, RDFS.subClassOf.asNode(), Node.ANY).forEachRemaining(x -> more.add(x.getObject()));
      for (Node n : more) {
        if (n.isURI() && out.add(n.getURI())) {
          work.push(n.getURI());
        }
      }
    }
    return out;
  }

  /** Every class some individual of the knowledge is asserted to be. */
  public Set<String> assertedClasses() {
    Set<String> out = new HashSet<>();
    knowledge.find(Node.ANY, org.apache.jena.vocabulary.RDF.type.asNode(), Node.ANY).forEachRemaining(t -> {
      if (t.getObject().isURI()) {
        out.add(t.getObject().getURI());
      }
    });
    return out;
  }

  /** The classes the knowledge asserts for one individual. */
  public Set<String> classesOf(String individual) {
    Set<String> out = new HashSet<>();
    knowledge.find(RepoVocabulary.uri(individual), org.apache.jena.vocabulary.RDF.type.asNode(), Node.ANY)
        .forEachRemaining(t -> {
          if (t.getObject().isURI()) {
            out.add(t.getObject().getURI());
          }
        });
    return out;
  }

  private void objects(Node s, Node p, Set<Node> into) {
    knowledge.find(s, p, Node.ANY).forEachRemaining(t -> into.add(t.getObject()));
  }

  private void subjects(Node p, Node o, Set<Node> into) {
    knowledge.find(Node.ANY, p, o).forEachRemaining(t -> into.add(t.getSubject()));
  }

  /** The IRIs a rule's body mentions: a SPARQL literal's patterns, or what a SHACL shape reaches. */
  private void ruleBody(Node rule, Set<Node> into) {
    if (rule.isLiteral()) {
      try {
        Query q = QueryFactory.create(rule.getLiteralLexicalForm());
        OpWalker.walk(Algebra.compile(q), new OpVisitorBase() {
          @Override
          public void visit(OpBGP bgp) {
            for (Triple t : bgp.getPattern()) {
              into.add(t.getPredicate());
              if (t.getObject().isURI()) {
                into.add(t.getObject());
              }
            }
          }

          @Override
          public void visit(OpPath path) {
            if (path.getTriplePath().getObject().isURI()) {
              into.add(path.getTriplePath().getObject());
            }
          }
        });
      } catch (RuntimeException e) {
        // A rule that does not parse establishes nothing; the resolver reports it.
      }
      return;
    }
    Set<Node> seen = new HashSet<>();
    Deque<Node> work = new ArrayDeque<>();
    work.push(rule);
    while (!work.isEmpty() && seen.size() < 1000) {
      Node n = work.pop();
      if (!seen.add(n)) {
        continue;
      }
      knowledge.find(n, Node.ANY, Node.ANY).forEachRemaining(t -> {
        Node o = t.getObject();
        if (o.isURI()) {
          into.add(o);
        }
        if (o.isBlank()) {
          work.push(o);
        }
      });
    }
  }
}
