package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.UUID;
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
import org.apache.jena.sparql.modify.request.UpdateModify;
import org.apache.jena.sparql.syntax.ElementGroup;
import org.apache.jena.sparql.syntax.ElementNamedGraph;
import org.apache.jena.sparql.syntax.ElementPathBlock;
import org.apache.jena.update.UpdateRequest;
import org.apache.jena.vocabulary.RDF;

/**
 * The content model written as SPARQL Update operations built with Jena's syntax classes: data goes in as
 * nodes, never as text, so no name or IRI from a file can change what an operation does. Everything one
 * {@code add} or {@code remove} does is collected here and applied as one change ({@link Store#apply}: one
 * TDB2 write transaction, or one SPARQL Update request). Every change also replaces the catalog's change
 * stamp ({@code pddls:changeStamp}, a fresh UUID), by which readers know that what they cached is stale.
 */
public final class ContentWrites {

  private final UpdateRequest deletes = new UpdateRequest();
  private final List<Quad> inserts = new ArrayList<>();
  private long triples;

  /**
   * Everything as one SPARQL Update request: the deletions, then the insertions as {@code INSERT DATA}, and a
   * new change stamp ({@link #stamp}).
   */
  public UpdateRequest request() {
    UpdateRequest out = new UpdateRequest();
    deletes().getOperations().forEach(out::add);
    QuadDataAcc data = new QuadDataAcc();
    inserts().forEach(data::addQuad);
    out.add(new UpdateDataInsert(data));
    return out;
  }

  /** The deletions, the old change stamp's among them. */
  public UpdateRequest deletes() {
    UpdateRequest out = new UpdateRequest();
    deletes.getOperations().forEach(out::add);
    deleteWhere(out, List.of(quad(RepoVocabulary.CATALOG, RepoVocabulary.CHANGE_STAMP, Var.alloc("stamp"))));
    return out;
  }

  /** The insertions, a new change stamp among them. */
  public List<Quad> inserts() {
    List<Quad> out = new ArrayList<>(inserts.size() + 1);
    out.addAll(inserts);
    out.add(quad(RepoVocabulary.CATALOG, RepoVocabulary.CHANGE_STAMP, literal(UUID.randomUUID().toString())));
    return out;
  }

  /** The deletions without the change stamp's: one piece of a change {@link ChangeWriter} writes. */
  public UpdateRequest ownDeletes() {
    UpdateRequest out = new UpdateRequest();
    deletes.getOperations().forEach(out::add);
    return out;
  }

  /** The insertions without a change stamp: one piece of a change {@link ChangeWriter} writes. */
  public List<Quad> ownInserts() {
    return List.copyOf(inserts);
  }

  /** Takes {@code piece}'s deletions and insertions into this change (its deletions run before all inserts). */
  public void absorb(ContentWrites piece) {
    piece.deletes.getOperations().forEach(deletes::add);
    inserts.addAll(piece.inserts);
    triples += piece.triples;
  }

  /** The triples the change writes (the change stamp not counted). */
  public long triples() {
    return triples;
  }

  public boolean isEmpty() {
    return deletes.getOperations().isEmpty() && inserts.isEmpty();
  }

  /** Removes a domain version: its graph and its catalog entries (skills, parameters, subtypes). */
  public void dropDomain(Node graph) {
    Var e = Var.alloc("e");
    Var b = Var.alloc("b");
    Var p = Var.alloc("p");
    Var o = Var.alloc("o");
    // The parameter nodes' triples only: a DELETE WHERE would take the entry's pddls:inDomain with them, and
    // the next operation would no longer find the entry.
    UpdateModify parameters = new UpdateModify();
    parameters.getDeleteAcc().addQuad(quad(b, p, o));
    parameters.setHasInsertClause(false);
    ElementPathBlock where = new ElementPathBlock();
    where.addTriple(Triple.create(e, RepoVocabulary.IN_DOMAIN, graph));
    where.addTriple(Triple.create(e, RepoVocabulary.HAS_PARAMETER, b));
    where.addTriple(Triple.create(b, p, o));
    ElementGroup group = new ElementGroup();
    group.addElement(new ElementNamedGraph(RepoVocabulary.CATALOG, where));
    parameters.setElement(group);
    deletes.add(parameters);
    deleteWhere(List.of(quad(e, RepoVocabulary.IN_DOMAIN, graph), quad(e, p, o)));
    deleteWhere(List.of(quad(graph, p, o)));
    deletes.add(new UpdateDrop(Target.create(graph), true));
  }

  /** Removes a knowledge graph and its catalog record. */
  public void dropKnowledge(Node graph) {
    deleteWhere(List.of(quad(graph, Var.alloc("p"), Var.alloc("o"))));
    deletes.add(new UpdateDrop(Target.create(graph), true));
  }

  private void deleteWhere(List<Quad> pattern) {
    deleteWhere(deletes, pattern);
  }

  private static void deleteWhere(UpdateRequest into, List<Quad> pattern) {
    QuadAcc acc = new QuadAcc();
    pattern.forEach(acc::addQuad);
    into.add(new UpdateDeleteWhere(acc));
  }

  private static Quad quad(Node s, Node p, Node o) {
    return new Quad(RepoVocabulary.CATALOG, s, p, o);
  }

  /** Every triple of {@code content} into the named graph {@code graph}. */
  public void insertGraph(Node graph, Graph content) {
    content.find().forEachRemaining(t -> insert(graph, t));
  }

  public void insert(Node graph, Triple t) {
    inserts.add(new Quad(graph, t));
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
