<?xml version="1.0" encoding="utf-8"?>
<!-- A distant sensor: the radiance leaving the floor straight upwards, averaged over the floor (its target shape), the lamp's back and the objects in the way included. -->
<scene version="3.0.0">
    <default name="spp" value="4096"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="distant">
        <vector name="direction" x="0" y="-1" z="0"/>
        <shape type="rectangle" name="target">
            <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        </shape>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/><rfilter type="box"/></film>
    </sensor>
    <include filename="sensors-stage.xml"/>
</scene>
