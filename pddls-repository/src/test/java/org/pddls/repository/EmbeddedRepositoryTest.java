package org.pddls.repository;

/** The repository suite on an embedded TDB2 dataset in a folder. */
class EmbeddedRepositoryTest extends RepositoryContract {

  @Override
  SkillRepository newRepository() {
    return SkillRepository.open(work.resolve("repo"));
  }
}
