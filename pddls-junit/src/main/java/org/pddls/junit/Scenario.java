package org.pddls.junit;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One planning scenario of a skill library: PDDLS domain(s), a problem and the knowledge it is resolved
 * against, as files or as text. Immutable; build with {@link #builder()}:
 *
 * <pre>{@code
 * Scenario s = Scenario.builder()
 *     .domain(Path.of("src/main/pddls/domain.pddls"))
 *     .problem(Path.of("src/test/pddls/problem.pddls"))
 *     .knowledge(Path.of("src/main/knowledge/commonsense.ttl"))
 *     .knowledge(Path.of("src/test/knowledge/scene.ttl"))
 *     .build();
 * }</pre>
 *
 * <p>Two scenarios with equal knowledge (the same files or texts, in the same order) share a resolver under
 * {@link PddlsExtension}.
 *
 * @param name how failures name it (default: the problem's file name, or "problem")
 * @param domains the domains, the one the problem names among them
 * @param problem the problem
 * @param knowledge the knowledge documents, in order
 * @param planTimeout the embedded planner's time limit
 */
public record Scenario(String name, List<Source> domains, Source problem, List<Source> knowledge,
    Duration planTimeout) {

  /** A file, or a text with the name its diagnostics use. */
  public record Source(Path file, String name, String text) {
    public Source {
      if ((file == null) == (text == null)) {
        throw new IllegalArgumentException("a source is a file or a text");
      }
      name = file != null ? file.toString() : Objects.requireNonNull(name, "name");
    }

    static Source of(Path file) {
      return new Source(Objects.requireNonNull(file, "file"), null, null);
    }

    static Source of(String name, String text) {
      return new Source(null, name, Objects.requireNonNull(text, "text"));
    }
  }

  public Scenario {
    Objects.requireNonNull(name, "name");
    domains = List.copyOf(domains);
    Objects.requireNonNull(problem, "problem");
    knowledge = List.copyOf(knowledge);
    Objects.requireNonNull(planTimeout, "planTimeout");
    if (domains.isEmpty()) {
      throw new IllegalArgumentException("a scenario needs a domain");
    }
  }

  public static Builder builder() {
    return new Builder();
  }

  @Override
  public String toString() {
    return name;
  }

  /** Builds a {@link Scenario}; not thread-safe. */
  public static final class Builder {
    private String name;
    private final List<Source> domains = new ArrayList<>();
    private Source problem;
    private final List<Source> knowledge = new ArrayList<>();
    private Duration planTimeout = Duration.ofSeconds(60);

    private Builder() {}

    public Builder name(String value) {
      this.name = Objects.requireNonNull(value, "name");
      return this;
    }

    /** A domain file; repeatable (several vendors' domains merge). */
    public Builder domain(Path file) {
      domains.add(Source.of(file));
      return this;
    }

    /** A domain as text; repeatable. */
    public Builder domain(String text) {
      domains.add(Source.of("domain-" + (domains.size() + 1) + ".pddls", text));
      return this;
    }

    public Builder problem(Path file) {
      this.problem = Source.of(file);
      return this;
    }

    public Builder problem(String text) {
      this.problem = Source.of("problem.pddls", text);
      return this;
    }

    /** A knowledge file (Turtle, RDF/XML, JSON-LD, OWL, ...); repeatable. */
    public Builder knowledge(Path file) {
      knowledge.add(Source.of(file));
      return this;
    }

    /** Knowledge as text, its syntax told from the content; repeatable. */
    public Builder knowledge(String text) {
      knowledge.add(Source.of("knowledge-" + (knowledge.size() + 1), text));
      return this;
    }

    public Builder planTimeout(Duration value) {
      this.planTimeout = Objects.requireNonNull(value, "planTimeout");
      return this;
    }

    public Scenario build() {
      if (problem == null) {
        throw new IllegalStateException("a scenario needs a problem");
      }
      String n = name != null ? name
          : problem.file() != null ? String.valueOf(problem.file().getFileName()) : "problem";
      return new Scenario(n, domains, problem, knowledge, planTimeout);
    }
  }
}
