package org.pddls.core.write;

/**
 * Typed writer settings with defaults.
 *
 * @param includeContext write the PDDLS {@code :context} and the {@code :semantics} requirement; false gives
 *     plain PDDL that any planner reads
 * @param indent spaces per level
 */
public record WriterSettings(boolean includeContext, int indent) {

  public static final WriterSettings PDDLS = new WriterSettings(true, 2);
  public static final WriterSettings PLAIN_PDDL = new WriterSettings(false, 2);
}
