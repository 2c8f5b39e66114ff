package org.pddls.repository.internal;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.datatypes.xsd.XSDDatatype;
import org.apache.jena.sparql.core.Quad;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.modify.request.QuadAcc;
import org.apache.jena.sparql.modify.request.QuadDataAcc;
import org.apache.jena.sparql.modify.request.Target;
import org.apache.jena.sparql.modify.request.UpdateDataInsert;
import org.apache.jena.sparql.modify.request.UpdateDeleteWhere;
import org.apache.jena.sparql.modify.request.UpdateDrop;
import org.apache.jena.update.UpdateRequest;
import org.apache.jena.vocabulary.RDF;

/**
 * The content model written as SPARQL Update operations built with Jena's syntax classes: data goes in as
 * nodes, never as text, so no name or IRI from a file can change what an operation does. Everything one
 * {@code add} or {@code remove} does is collected in one {@link UpdateRequest}.
 */
public final class ContentWrites {

  private final UpdateRequest request = new UpdateRequest();
  private final QuadDataAcc inserts = new QuadDataAcc();
  private long triples;

  public UpdateRequest request() {
    UpdateRequest out = new UpdateRequest();
    request.getOperations().forEach(out::add);
    if (!inserts.getQuads().isEmpty()) {
      out.add(new UpdateDataInsert(inserts));
    }
    return out;
  }

  public long triples() {
    return triples;
  }

  public boolean isEmpty() {
    return request.getOperations().isEmpty() && inserts.getQuads().isEmpty();
  }

  /** Removes a domain version: its graph and its catalog entries (skills, parameters, subtypes). */
  public void dropDomain(Node graph) {
    Var e = Var.alloc("e");
    Var b = Var.alloc("b");
    Var p = Var.alloc("p");
    Var o = Var.alloc("o");
    deleteWhere(List.of(
        quad(e, RepoVocabulary.IN_DOMAIN, graph),
        quad(e, RepoVocabulary.HAS_PARAMETER, b),
        quad(b, p, o)));
    deleteWhere(List.of(quad(e, RepoVocabulary.IN_DOMAIN, graph), quad(e, p, o)));
    deleteWhere(List.of(quad(graph, p, o)));
    request.add(new UpdateDrop(Target.create(graph), true));
  }

  /** Removes a knowledge graph and its catalog record. */
  public void dropKnowledge(Node graph) {
    deleteWhere(List.of(quad(graph, Var.alloc("p"), Var.alloc("o"))));
    request.add(new UpdateDrop(Target.create(graph), true));
  }

  private void deleteWhere(List<Quad> pattern) {
    QuadAcc acc = new QuadAcc();
    pattern.forEach(acc::addQuad);
    request.add(new UpdateDeleteWhere(acc));
  }

  private static Quad quad(Node s, Node p, Node o) {
    return new Quad(RepoVocabulary.CATALOG, s, p, o);
  }

  /** Every triple of {@code content} into the named graph {@code graph}. */
  public void insertGraph(Node graph, Graph content) {
    content.find().forEachRemaining(t -> insert(graph, t));
  }

  public void insert(Node graph, Triple t) {
    inserts.addQuad(new Quad(graph, t));
    triples++;
  }

  public void insert(Node graph, Node s, Node p, Node o) {
    insert(graph, Triple.create(s, p, o));
  }

  /** A catalog triple. */
  public void catalog(Node s, Node p, Node o) {
    insert(RepoVocabulary.CATALOG, s, p, o);
  }

  public static Node literal(String text) {
    return NodeFactory.createLiteralString(text);
  }

  public static Node integer(long value) {
    return NodeFactory.createLiteralDT(Long.toString(value), XSDDatatype.XSDinteger);
  }

  public static Node type() {
    return RDF.Nodes.type;
  }
}
