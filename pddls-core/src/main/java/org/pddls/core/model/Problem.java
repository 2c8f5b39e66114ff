package org.pddls.core.model;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * A PDDL 3.1 problem, with the PDDLS {@code :context}. Immutable; build one with {@link #builder(String,
 * String)} or derive one with {@link #toBuilder()}. Optional sections are {@code null} when absent.
 */
public record Problem(
    String name,
    String domain,
    List<String> requirements,
    Context context,
    List<TypedName> objects,
    List<InitElement> init,
    Formula goal,
    Formula constraints,
    Metric metric,
    Length length,
    SourceSpan span)
    implements PddlDocument {

  public Problem {
    Objects.requireNonNull(name, "name");
    Objects.requireNonNull(domain, "domain");
    requirements = List.copyOf(requirements);
    objects = List.copyOf(objects);
    init = List.copyOf(init);
    span = Objects.requireNonNullElse(span, SourceSpan.NONE);
  }

  public static Builder builder(String name, String domain) {
    return new Builder(name, domain);
  }

  /** Whether this problem's {@code (:domain ...)} names {@code domain} (names compare without case). */
  public boolean isFor(Domain domain) {
    return PddlNames.same(this.domain, domain.name());
  }

  /** Of {@code domains}, the first one this problem names. */
  public Optional<Domain> domainAmong(Collection<Domain> domains) {
    return domains.stream().filter(this::isFor).findFirst();
  }

  public Builder toBuilder() {
    Builder b = new Builder(name, domain);
    b.requirements.addAll(requirements);
    b.context = context;
    b.objects.addAll(objects);
    b.init.addAll(init);
    b.goal = goal;
    b.constraints = constraints;
    b.metric = metric;
    b.length = length;
    b.span = span;
    return b;
  }

  /** Builds a {@link Problem}; not thread-safe, as builders are. */
  public static final class Builder {
    private String name;
    private String domain;
    private final List<String> requirements = new ArrayList<>();
    private Context context;
    private final List<TypedName> objects = new ArrayList<>();
    private final List<InitElement> init = new ArrayList<>();
    private Formula goal;
    private Formula constraints;
    private Metric metric;
    private Length length;
    private SourceSpan span = SourceSpan.NONE;

    private Builder(String name, String domain) {
      this.name = name;
      this.domain = domain;
    }

    public Builder name(String value) {
      this.name = value;
      return this;
    }

    public Builder domain(String value) {
      this.domain = value;
      return this;
    }

    public Builder requirement(String value) {
      requirements.add(value);
      return this;
    }

    public Builder requirements(List<String> values) {
      requirements.clear();
      requirements.addAll(values);
      return this;
    }

    public Builder context(Context value) {
      this.context = value;
      return this;
    }

    public Builder object(TypedName value) {
      objects.add(value);
      return this;
    }

    public Builder objects(List<TypedName> values) {
      objects.clear();
      objects.addAll(values);
      return this;
    }

    public Builder init(InitElement value) {
      init.add(value);
      return this;
    }

    public Builder init(List<InitElement> values) {
      init.clear();
      init.addAll(values);
      return this;
    }

    public Builder goal(Formula value) {
      this.goal = value;
      return this;
    }

    public Builder constraints(Formula value) {
      this.constraints = value;
      return this;
    }

    public Builder metric(Metric value) {
      this.metric = value;
      return this;
    }

    public Builder length(Length value) {
      this.length = value;
      return this;
    }

    public Builder span(SourceSpan value) {
      this.span = value;
      return this;
    }

    public Problem build() {
      return new Problem(
          name, domain, requirements, context, objects, init, goal, constraints, metric, length, span);
    }
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
