<?xml version="1.0" encoding="utf-8"?>
<!-- An irradiance meter on a square of the floor in the sphere's half shadow: it receives the lamp's light, the sky's and the light the scene reflects. -->
<scene version="3.0.0">
    <default name="spp" value="4096"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="-90"/><translate value="0.4, 0.001, 0.6"/></transform>
        <sensor type="irradiancemeter">
            <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
            <film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/><rfilter type="box"/></film>
        </sensor>
    </shape>
    <include filename="sensors-stage.xml"/>
</scene>
