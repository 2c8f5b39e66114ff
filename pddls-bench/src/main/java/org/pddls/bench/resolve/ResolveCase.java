package org.pddls.bench.resolve;

import java.nio.file.Path;
import java.util.List;
import java.util.Set;

/**
 * One input of the resolve benchmark: domain(s), problem and knowledge files (the same files the CLI reads
 * cold and the library reads warm), and the facts the resolver must add, computed apart from the resolver.
 *
 * @param size the scaled problem's N, or 0 for a scenario
 * @param expected every fact the resolver must add, and no other: {@code [predicate, arg1, arg2, ...]}
 * @param expectedFrom how {@code expected} was obtained (for the report)
 */
public record ResolveCase(String name, int size, List<Path> domains, Path problem, List<Path> knowledge,
    Set<List<String>> expected, String expectedFrom) {

  public ResolveCase {
    domains = List.copyOf(domains);
    knowledge = List.copyOf(knowledge);
    // Not Set.copyOf: its open addressing probes badly on a million similar lists (N=3000).
    expected = java.util.Collections.unmodifiableSet(new java.util.HashSet<>(expected));
  }
}
