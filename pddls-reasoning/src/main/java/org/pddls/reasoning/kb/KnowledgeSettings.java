package org.pddls.reasoning.kb;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.pddls.jena.context.ContextSettings;

/**
 * How knowledge files are read. The defaults read only the files given: imports resolve only through a
 * catalog or an import folder (none by default), nothing is fetched, JSON-LD contexts load nothing.
 * Immutable; build with {@link #builder()}.
 *
 * @param catalog an OASIS XML catalog ({@code catalog-v001.xml}, as Protégé writes it) mapping ontology IRIs
 *     to local files, or null
 * @param importFolders folders in which an imported IRI {@code .../name} (or {@code ...#}, {@code .../name.ext})
 *     is looked up as a file {@code name.EXT} for every known extension, after the catalog
 * @param remoteImportPrefixes IRI prefixes whose imports may be fetched over http(s); empty by default
 * @param followImports false ignores {@code owl:imports} altogether (the triples stay)
 * @param jsonLd the policy of the JSON-LD document loader (contexts referenced by JSON-LD files)
 * @param remoteTimeout connect and read timeout of one remote fetch
 * @param maxRemoteBytes the largest document fetched
 * @param entityExpansionLimit the most XML entity expansions the OWL API's XML parser does (RDF/XML through
 *     Jena is bounded by the JDK's limit, 64,000 by default)
 * @param maxErrors how many syntax errors are reported before giving up
 */
public record KnowledgeSettings(
    Path catalog,
    List<Path> importFolders,
    List<String> remoteImportPrefixes,
    boolean followImports,
    ContextSettings jsonLd,
    Duration remoteTimeout,
    long maxRemoteBytes,
    int entityExpansionLimit,
    int maxErrors) {

  public static final KnowledgeSettings DEFAULT = builder().build();

  public KnowledgeSettings {
    importFolders = List.copyOf(importFolders);
    remoteImportPrefixes = List.copyOf(remoteImportPrefixes);
    Objects.requireNonNull(jsonLd, "jsonLd");
    Objects.requireNonNull(remoteTimeout, "remoteTimeout");
  }

  public static Builder builder() {
    return new Builder();
  }

  /** Builds {@link KnowledgeSettings}; not thread-safe. */
  public static final class Builder {
    private Path catalog;
    private final List<Path> importFolders = new ArrayList<>();
    private final List<String> remoteImportPrefixes = new ArrayList<>();
    private boolean followImports = true;
    private ContextSettings jsonLd = ContextSettings.DEFAULT;
    private Duration remoteTimeout = Duration.ofSeconds(10);
    private long maxRemoteBytes = 64L << 20;
    private int entityExpansionLimit = 10_000;
    private int maxErrors = 100;

    private Builder() {}

    public Builder catalog(Path value) {
      this.catalog = value;
      return this;
    }

    public Builder importFolder(Path folder) {
      importFolders.add(folder.toAbsolutePath().normalize());
      return this;
    }

    /** Allows fetching imports whose IRI starts with {@code prefix}. */
    public Builder allowRemoteImports(String prefix) {
      remoteImportPrefixes.add(Objects.requireNonNull(prefix, "prefix"));
      return this;
    }

    public Builder followImports(boolean value) {
      this.followImports = value;
      return this;
    }

    public Builder jsonLd(ContextSettings value) {
      this.jsonLd = value;
      return this;
    }

    public Builder remoteTimeout(Duration value) {
      this.remoteTimeout = value;
      return this;
    }

    public Builder maxRemoteBytes(long value) {
      this.maxRemoteBytes = value;
      return this;
    }

    public Builder entityExpansionLimit(int value) {
      this.entityExpansionLimit = value;
      return this;
    }

    public Builder maxErrors(int value) {
      this.maxErrors = value;
      return this;
    }

    public KnowledgeSettings build() {
      return new KnowledgeSettings(
          catalog,
          importFolders,
          remoteImportPrefixes,
          followImports,
          jsonLd,
          remoteTimeout,
          maxRemoteBytes,
          entityExpansionLimit,
          maxErrors);
    }
  }
}
