package org.pddls.reasoning.cp;

import java.time.Duration;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import java.util.Objects;

/**
 * Bounds and vocabulary of conditional-predicate evaluation. Immutable; build with {@link #builder()}.
 *
 * @param timeout the longest one rule may run (a SPARQL query, one SHACL-AF rule run, one pair-shape
 *     validation run); an exceeded bound is an error naming the rule
 * @param maxResults the most facts (SELECT rows, CONSTRUCT or SHACL-AF triples) one rule may give before it
 *     is stopped with an error: a cap on result size, not a silent truncation
 * @param maxPairCandidates the most argument tuples a pair shape may validate (the product of the candidate
 *     counts, e.g. N x M)
 * @param parametersClass the class of the reified argument tuple a pair shape validates
 * @param deadline the run's overall deadline: each rule gets {@code timeout} or what is left, the smaller
 *     ({@link #ruleTimeout()}); {@link Deadline#NONE} by default
 * @param paramPrefix argument property prefix of the reified tuple ({@code prefix + 1}, {@code prefix + 2})
 */
public record CpSettings(
    Duration timeout, long maxResults, long maxPairCandidates, String parametersClass, String paramPrefix,
    Deadline deadline) {

  public static final CpSettings DEFAULT = builder().build();

  public CpSettings {
    Objects.requireNonNull(timeout, "timeout");
    if (timeout.isNegative() || timeout.isZero()) {
      throw new IllegalArgumentException("timeout must be positive: " + timeout);
    }
    if (maxResults < 1 || maxPairCandidates < 1) {
      throw new IllegalArgumentException("caps must be positive");
    }
    Objects.requireNonNull(parametersClass, "parametersClass");
    Objects.requireNonNull(paramPrefix, "paramPrefix");
    Objects.requireNonNull(deadline, "deadline");
  }

  /**
   * The bound of the rule starting now: {@link #timeout()} cut to what is left before {@link #deadline()} and
   * before the deadline of the call running on this thread ({@link CallDeadline}).
   */
  public Duration ruleTimeout() {
    return CallDeadline.bound(deadline.bound(timeout));
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    return new Builder()
        .timeout(timeout)
        .maxResults(maxResults)
        .maxPairCandidates(maxPairCandidates)
        .parametersClass(parametersClass)
        .paramPrefix(paramPrefix)
        .deadline(deadline);
  }

  /** Builds {@link CpSettings}; not thread-safe. */
  public static final class Builder {
    private Duration timeout = Duration.ofSeconds(60);
    private Deadline deadline = Deadline.NONE;
    private long maxResults = 1_000_000;
    private long maxPairCandidates = 4_000_000;
    private String parametersClass = CpVocabulary.PARAMETERS_CLASS;
    private String paramPrefix = CpVocabulary.PARAM_PREFIX;

    private Builder() {}

    public Builder timeout(Duration value) {
      this.timeout = value;
      return this;
    }

    public Builder maxResults(long value) {
      this.maxResults = value;
      return this;
    }

    public Builder maxPairCandidates(long value) {
      this.maxPairCandidates = value;
      return this;
    }

    public Builder parametersClass(String value) {
      this.parametersClass = value;
      return this;
    }

    public Builder paramPrefix(String value) {
      this.paramPrefix = value;
      return this;
    }

    public Builder deadline(Deadline value) {
      this.deadline = value;
      return this;
    }

    public CpSettings build() {
      return new CpSettings(timeout, maxResults, maxPairCandidates, parametersClass, paramPrefix, deadline);
    }
  }
}
