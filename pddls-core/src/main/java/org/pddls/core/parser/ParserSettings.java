package org.pddls.core.parser;

/**
 * Typed parser settings with defaults; immutable, built by {@link #builder()}.
 *
 * @param strict reject the quirks of published benchmarks (sections out of order, ...) instead of warning
 * @param maxNestingDepth deepest parenthesis nesting accepted; deeper input is an error, not a stack overflow
 * @param maxErrors errors reported before giving up on an input
 * @param maxInputBytes largest input read
 */
public record ParserSettings(boolean strict, int maxNestingDepth, int maxErrors, long maxInputBytes) {

  public static final ParserSettings DEFAULT = builder().build();

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    return new Builder().strict(strict).maxNestingDepth(maxNestingDepth).maxErrors(maxErrors)
        .maxInputBytes(maxInputBytes);
  }

  public static final class Builder {
    private boolean strict = false;
    private int maxNestingDepth = 1000;
    private int maxErrors = 100;
    private long maxInputBytes = 1L << 30;

    public Builder strict(boolean value) {
      this.strict = value;
      return this;
    }

    public Builder maxNestingDepth(int value) {
      this.maxNestingDepth = value;
      return this;
    }

    public Builder maxErrors(int value) {
      this.maxErrors = value;
      return this;
    }

    public Builder maxInputBytes(long value) {
      this.maxInputBytes = value;
      return this;
    }

    public ParserSettings build() {
      return new ParserSettings(strict, maxNestingDepth, maxErrors, maxInputBytes);
    }
  }
}
