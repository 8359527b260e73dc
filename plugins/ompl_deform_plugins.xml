<library path="ompl_deform_plugins">
  <class name="ompl_deform_plugins/DeformationPRMstar"
         type="ompl_deform_plugins::DeformationPRMstarFactory"
         base_class_type="ompl_deform_plugins::PlannerFactory">
    <description>DeformationPRMstar with the deformation objective of a scene file installed
      (parameters: scene, alpha, risk_factor, max_nearest_neighbors, threads, name).</description>
  </class>
  <class name="ompl_deform_plugins/DeformationCostObjective"
         type="ompl_deform_plugins::DeformationCostObjectiveFactory"
         base_class_type="ompl_deform_plugins::ObjectiveFactory">
    <description>Thesis Eq. 6.1 over the deformables of a scene file (parameters: scene, alpha,
      risk_factor).</description>
  </class>
  <class name="ompl_deform_plugins/DeformableStateValidityChecker"
         type="ompl_deform_plugins::DeformableStateValidityCheckerFactory"
         base_class_type="ompl_deform_plugins::ValidityCheckerFactory">
    <description>Rigid obstacles of a scene file, deformables passable (parameters: scene,
      collision, motion_validator).</description>
  </class>
</library>
