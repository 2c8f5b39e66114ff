package org.pddls.reasoning.owl;

import java.time.Duration;
import java.util.Objects;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;

/**
 * How HermiT is run and what is materialized. Immutable; build with {@link #builder()}.
 *
 * @param timeout the longest one reasoning task (loading, classification, realization, one
 *     materialization) may take; HermiT's own timeout and a watchdog that interrupts it
 * @param explanationTimeout the time given to finding a justification of an inconsistency; after it the
 *     error is reported without one
 * @param checkProfile warn when the ontology is outside OWL 2 DL
 * @param maxProfileWarnings how many OWL 2 DL violations are listed (the count is always given)
 * @param classHierarchy materialize {@code rdfs:subClassOf} between named classes (transitive closure,
 *     without {@code owl:Thing}) and {@code owl:equivalentClass}
 * @param propertyHierarchy materialize {@code rdfs:subPropertyOf} between named object properties and
 *     {@code owl:equivalentProperty}
 * @param propertyAssertions materialize object property assertions among the individuals asked for
 * @param maxPairQuestions the most candidate pairs (|S|² for S individuals asked for) decided one by one per
 *     object property; beyond it HermiT enumerates the property's instances over the whole ABox instead
 * @param enumerationShare when S holds at least this share (0..1] of the knowledge's named individuals,
 *     the property is enumerated even below {@code maxPairQuestions} (the whole ABox is asked for anyway)
 * @param deadline the run's overall deadline: each task gets {@code timeout} or what is left, the smaller
 *     ({@link #taskTimeout()}); {@link Deadline#NONE} by default
 * @param structural answer by the structural closure, without the OWL API and HermiT, when the knowledge lies
 *     in the fragment where that closure is what HermiT entails (see {@link OwlReasoner}); false always runs
 *     HermiT. True by default
 */
public record ReasonerSettings(
    Duration timeout,
    Duration explanationTimeout,
    boolean checkProfile,
    int maxProfileWarnings,
    boolean classHierarchy,
    boolean propertyHierarchy,
    boolean propertyAssertions,
    long maxPairQuestions,
    double enumerationShare,
    Deadline deadline,
    boolean structural) {

  public static final ReasonerSettings DEFAULT = builder().build();

  public ReasonerSettings {
    Objects.requireNonNull(timeout, "timeout");
    Objects.requireNonNull(explanationTimeout, "explanationTimeout");
    Objects.requireNonNull(deadline, "deadline");
    if (timeout.isNegative() || timeout.isZero()) {
      throw new IllegalArgumentException("timeout must be positive: " + timeout);
    }
    if (maxPairQuestions < 0) {
      throw new IllegalArgumentException("maxPairQuestions must not be negative: " + maxPairQuestions);
    }
    if (!(enumerationShare > 0 && enumerationShare <= 1)) {
      throw new IllegalArgumentException("enumerationShare must be in (0, 1]: " + enumerationShare);
    }
  }

  public static Builder builder() {
    return new Builder();
  }

  /**
   * The bound of the task starting now: {@link #timeout()} cut to what is left before {@link #deadline()} and
   * before the deadline of the call running on this thread ({@link CallDeadline}).
   */
  public Duration taskTimeout() {
    return CallDeadline.bound(deadline.bound(timeout));
  }

  public Builder toBuilder() {
    return new Builder().timeout(timeout).explanationTimeout(explanationTimeout).checkProfile(checkProfile)
        .maxProfileWarnings(maxProfileWarnings).classHierarchy(classHierarchy).propertyHierarchy(propertyHierarchy)
        .propertyAssertions(propertyAssertions).maxPairQuestions(maxPairQuestions).enumerationShare(enumerationShare)
        .deadline(deadline).structural(structural);
  }

  /** Builds {@link ReasonerSettings}; not thread-safe. */
  public static final class Builder {
    private Duration timeout = Duration.ofSeconds(60);
    private Duration explanationTimeout = Duration.ofSeconds(10);
    private boolean checkProfile = true;
    private int maxProfileWarnings = 5;
    private boolean classHierarchy = true;
    private boolean propertyHierarchy = true;
    private boolean propertyAssertions = true;
    private long maxPairQuestions = 10_000;
    private double enumerationShare = 0.9;
    private Deadline deadline = Deadline.NONE;
    private boolean structural = true;

    private Builder() {}

    public Builder timeout(Duration value) {
      this.timeout = value;
      return this;
    }

    public Builder explanationTimeout(Duration value) {
      this.explanationTimeout = value;
      return this;
    }

    public Builder checkProfile(boolean value) {
      this.checkProfile = value;
      return this;
    }

    public Builder maxProfileWarnings(int value) {
      this.maxProfileWarnings = value;
      return this;
    }

    public Builder classHierarchy(boolean value) {
      this.classHierarchy = value;
      return this;
    }

    public Builder propertyHierarchy(boolean value) {
      this.propertyHierarchy = value;
      return this;
    }

    public Builder propertyAssertions(boolean value) {
      this.propertyAssertions = value;
      return this;
    }

    /** 0 always enumerates (HermiT's {@code getObjectPropertyValues} over the whole ABox). */
    public Builder maxPairQuestions(long value) {
      this.maxPairQuestions = value;
      return this;
    }

    public Builder enumerationShare(double value) {
      this.enumerationShare = value;
      return this;
    }

    public Builder deadline(Deadline value) {
      this.deadline = value;
      return this;
    }

    /** False forces HermiT even for knowledge the structural closure answers exactly. */
    public Builder structural(boolean value) {
      this.structural = value;
      return this;
    }

    public ReasonerSettings build() {
      return new ReasonerSettings(
          timeout, explanationTimeout, checkProfile, maxProfileWarnings, classHierarchy,
          propertyHierarchy, propertyAssertions, maxPairQuestions, enumerationShare, deadline, structural);
    }
  }
}
