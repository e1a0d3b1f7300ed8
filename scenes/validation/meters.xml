<?xml version="1.0" encoding="utf-8"?>
<!-- Two meters side by side in a batch: a radiance meter looking at the sphere, an irradiance meter on a small square above the scene (a shape of the batch only). distant.xml has the distant sensor: Mitsuba 3.9.1 gives a distant sensor nested in a batch no scene bounds (its batch does not pass set_scene on). -->
<scene version="3.0.0">
    <default name="spp" value="4096"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="batch">
        <sensor type="radiancemeter">
            <point name="origin" x="0" y="1" z="4"/>
            <vector name="direction" x="0.6" y="-0.6" z="-3.2"/>
            <film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/><rfilter type="box"/></film>
        </sensor>
        <shape type="rectangle">
            <transform name="to_world"><scale value="0.3"/><rotate x="1" angle="90"/><translate value="0.5, 1.5, 0.5"/></transform>
            <sensor type="irradiancemeter"/>
        </shape>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="2"/><integer name="height" value="1"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <include filename="sensors-stage.xml"/>
</scene>
