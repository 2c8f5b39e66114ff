package org.pddls.resolver;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.GraphUtil;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * What one {@link Resolver#resolve(List, org.pddls.core.model.Problem, CallContext, ErrorHandler) resolve}
 * call adds to the resolver's knowledge, for that call only: the scene as perception just produced it (RDF
 * triples about the problem's objects: their types, sizes, poses), a time budget and a cancellation check.
 * Immutable (the graphs are copied); build with {@link #builder()}.
 *
 * <p>The budget bounds every stage, a running OWL task or rule too (it is the call's {@link
 * org.pddls.core.diag.CallDeadline}, which each task's and rule's own timeout is cut to), and is checked
 * between the resolver's stages (names and merge, OWL → CP → OWL, facts and types). The cancellation is
 * checked between stages; a stage already running finishes, bounded by the budget and the resolver's own
 * settings. Exceeded between stages: {@link ResolverException} {@code resolve-timeout}, within a task or
 * rule: its own timeout error ({@code reasoning-timeout}, {@code cp-timeout}); cancelled:
 * {@code resolve-cancelled}.
 *
 * @param scene named graphs of per-call knowledge, in the order given
 * @param timeout the call's budget, if any
 * @param cancelled true when the caller gave up (e.g. a new scene arrived); never null
 */
public record CallContext(List<Scene> scene, Optional<Duration> timeout, BooleanSupplier cancelled) {

  /** No scene knowledge, no budget, never cancelled. */
  public static final CallContext NONE = builder().build();

  /** One graph of scene knowledge and how provenance names it ("asserted in NAME"). */
  public record Scene(String name, Graph triples) {
    public Scene {
      Objects.requireNonNull(name, "name");
      Graph copy = GraphMemFactory.createGraphMem2Basic();
      GraphUtil.addInto(copy, triples);
      triples = new GraphReadOnly(copy);
    }
  }

  public CallContext {
    scene = List.copyOf(scene);
    Objects.requireNonNull(timeout, "timeout");
    Objects.requireNonNull(cancelled, "cancelled");
    timeout.ifPresent(t -> {
      if (t.isNegative() || t.isZero()) {
        throw new IllegalArgumentException("timeout must be positive: " + t);
      }
    });
  }

  public static Builder builder() {
    return new Builder();
  }

  /** Builds a {@link CallContext}; not thread-safe. */
  public static final class Builder {
    private final List<Scene> scene = new ArrayList<>();
    private Duration timeout;
    private BooleanSupplier cancelled = () -> false;

    private Builder() {}

    /** Triples of the scene (copied). */
    public Builder scene(String name, Graph triples) {
      scene.add(new Scene(name, triples));
      return this;
    }

    /**
     * Scene knowledge as text (Turtle, N-Triples, JSON-LD, RDF/XML, ...), read like a knowledge file.
     *
     * @param format its syntax, or null to tell it from the content
     * @throws org.pddls.reasoning.kb.KnowledgeException with the syntax errors, {@code NAME:LINE:COL}
     */
    public Builder scene(String name, String text, KnowledgeFormat format) {
      KnowledgeBase kb = KnowledgeBase.builder().add(name, text, format, null).build(ErrorHandler.silent());
      return scene(name, kb.graph());
    }

    public Builder timeout(Duration value) {
      this.timeout = Objects.requireNonNull(value, "timeout");
      return this;
    }

    /** Polled between stages; true stops the call with {@code resolve-cancelled}. */
    public Builder cancelled(BooleanSupplier value) {
      this.cancelled = Objects.requireNonNull(value, "cancelled");
      return this;
    }

    public CallContext build() {
      return new CallContext(scene, Optional.ofNullable(timeout), cancelled);
    }
  }
}
