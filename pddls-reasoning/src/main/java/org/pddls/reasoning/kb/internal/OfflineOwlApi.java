package org.pddls.reasoning.kb.internal;

import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.MissingImportHandlingStrategy;
import org.semanticweb.owlapi.model.OWLOntologyLoaderConfiguration;
import org.semanticweb.owlapi.model.OWLOntologyManager;

/**
 * OWL API managers that never load anything by themselves. Imports are resolved by the knowledge base (its
 * catalog, folders and allowed prefixes) at the triple level, before the OWL API sees the merged graph, so
 * the OWL API's own import loading is switched off: every import IRI maps to a local file that does not exist
 * opened ({@code urn:}), and a missing import is silently skipped.
 */
public final class OfflineOwlApi {

  private static final IRI NOWHERE = IRI.create("file:///pddls-owl-api-never-loads-imports/none.owl");

  private OfflineOwlApi() {}

  public static OWLOntologyManager manager() {
    OWLOntologyManager m = OWLManager.createOWLOntologyManager();
    m.getIRIMappers().clear();
    m.getIRIMappers().add(iri -> NOWHERE);
    m.setOntologyLoaderConfiguration(loaderConfiguration(10_000));
    return m;
  }

  public static OWLOntologyLoaderConfiguration loaderConfiguration(int entityExpansionLimit) {
    return new OWLOntologyLoaderConfiguration()
        .setMissingImportHandlingStrategy(MissingImportHandlingStrategy.SILENT)
        .setFollowRedirects(false)
        .setEntityExpansionLimit(Integer.toString(entityExpansionLimit))
        .setReportStackTraces(false);
  }
}
