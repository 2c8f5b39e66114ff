package org.pddls.repository.internal;

/** A change to a remote store: the pieces collected, then sent as one SPARQL Update request on commit. */
final class OneRequestChange implements ChangeWriter {

  private final Store store;
  private final ContentWrites all = new ContentWrites();

  OneRequestChange(Store store) {
    this.store = store;
  }

  @Override
  public void write(ContentWrites piece) {
    all.absorb(piece);
  }

  @Override
  public void commit() {
    if (!all.isEmpty()) {
      store.apply(all);
    }
  }

  @Override
  public void close() {}
}
