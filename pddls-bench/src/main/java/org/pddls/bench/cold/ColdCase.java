package org.pddls.bench.cold;

import java.nio.file.Path;
import java.util.List;

/**
 * One input of the cold-start benchmark, read alike by both tools: a domain, a problem and knowledge files.
 *
 * @param ibmReads whether IBM's {@code pddlsc} handles this input (it fails on some of the paper's examples)
 */
record ColdCase(String name, Path domain, Path problem, List<Path> knowledge, boolean ibmReads) {

  ColdCase {
    knowledge = List.copyOf(knowledge);
  }
}
