package org.pddls.reasoning.pipeline.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.cp.CpVocabulary;
import org.pddls.reasoning.cp.RuleSites;
import org.pddls.reasoning.internal.RecentValues;
import org.pddls.reasoning.kb.internal.TriplePositions;

/**
 * The rules' places in the pipeline's asserted graphs: the graph that states a rule names it, and when it
 * was read from a document the rule's line and column there. A rule stated by several sources is placed at
 * all of their names, never only the first.
 */
final class DocumentRuleSites implements RuleSites {

  private static final Node ESTABLISHED_WITH = NodeFactory.createURI(CpVocabulary.ESTABLISHED_WITH);

  private final List<AssertedGraph> sources;

  DocumentRuleSites(List<AssertedGraph> sources) {
    this.sources = List.copyOf(sources);
  }

  @Override
  public SourceSpan of(String predicate, Node rule) {
    return place(predicate, rule, "rule", (one, wanted) -> TriplePositions.locate(one.document(), wanted));
  }

  @Override
  public SourceSpan inside(String predicate, Node rule, int line, int column) {
    return place(predicate, rule, line + ":" + column,
        (one, wanted) -> TriplePositions.insideLiteral(one.document(), wanted, line, column));
  }

  private interface Locator {
    SourceSpan in(AssertedGraph source, Predicate<Triple> wanted);
  }

  /**
   * The places found last, by document (and its size and time of change, so an edited file is read again),
   * rule and position asked: a warm resolver reports a rule's warning on every call, and finding its place
   * reads the document.
   */
  private static final RecentValues<List<Object>, SourceSpan> FOUND = new RecentValues<>(64);

  private static List<Object> key(AssertedGraph source, String predicate, Node rule, String kind) {
    Path file = source.document().file();
    if (file == null) {
      return null;
    }
    try {
      BasicFileAttributes a = Files.readAttributes(file, BasicFileAttributes.class);
      return List.of(file.toAbsolutePath().toString(), a.size(), a.lastModifiedTime().toMillis(), predicate,
          rule.isBlank() ? "_:" : rule.toString(), kind);
    } catch (IOException | RuntimeException e) {
      return null;
    }
  }

  private SourceSpan place(String predicate, Node rule, String kind, Locator locator) {
    Predicate<Triple> wanted = statement(predicate, rule);
    List<AssertedGraph> stating = new ArrayList<>();
    for (AssertedGraph s : sources) {
      if (s.graph().find(NodeFactory.createURI(predicate), ESTABLISHED_WITH, Node.ANY).filterKeep(wanted).hasNext()) {
        stating.add(s);
      }
    }
    if (stating.isEmpty()) {
      return SourceSpan.NONE;
    }
    if (stating.size() == 1 && stating.get(0).document() != null) {
      AssertedGraph one = stating.get(0);
      List<Object> key = key(one, predicate, rule, kind);
      return key == null ? locator.in(one, wanted) : FOUND.get(key, k -> locator.in(one, wanted));
    }
    return SourceSpan.at(String.join(", ", stating.stream().map(AssertedGraph::name).toList()), 0, 0);
  }

  /** {@code predicate pddls:establishedWith rule}: a literal by its text, a blank node as any blank node. */
  private static Predicate<Triple> statement(String predicate, Node rule) {
    return t -> {
      if (!t.getSubject().isURI() || !t.getSubject().getURI().equals(predicate)
          || !t.getPredicate().equals(ESTABLISHED_WITH)) {
        return false;
      }
      Node o = t.getObject();
      if (rule.isLiteral()) {
        return o.isLiteral() && o.getLiteralLexicalForm().equals(rule.getLiteralLexicalForm());
      }
      return rule.isBlank() ? o.isBlank() : o.equals(rule);
    };
  }
}
