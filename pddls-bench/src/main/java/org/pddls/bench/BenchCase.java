package org.pddls.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * One input of the benchmark: a domain and a problem, parsed together as one unit of work (PDDL4J parses the
 * pair in one call, ours parses both files), so sizes and rates count both files.
 *
 * @param initAtoms init elements of the problem, or -1 until a parser has counted them
 */
public record BenchCase(String name, Path domain, Path problem, long domainBytes, long problemBytes,
    long initAtoms) {

  public static BenchCase of(String name, Path domain, Path problem, long initAtoms) {
    return new BenchCase(name, domain, problem, size(domain), size(problem), initAtoms);
  }

  public long totalBytes() {
    return domainBytes + problemBytes;
  }

  public BenchCase withInitAtoms(long count) {
    return new BenchCase(name, domain, problem, domainBytes, problemBytes, count);
  }

  private static long size(Path file) {
    try {
      return Files.size(file);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
