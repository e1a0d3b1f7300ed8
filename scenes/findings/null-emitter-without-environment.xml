<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3.9.1's path integrator shows a directly seen area light whose shape has a
     null BSDF only when the scene has an environment emitter. A one-sided rectangle
     light of radiance 1 with a null BSDF fills the view: every pixel must be 1. Without
     an environment Mitsuba renders 0; add a black constant environment (which adds no
     light) and it renders 1.
     mitsuba null-emitter-without-environment.xml -->
<scene version="3.0.0">
    <default name="spp" value="4"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="20"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="8"/>
            <integer name="height" value="8"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <bsdf type="null"/>
        <emitter type="area"><rgb name="radiance" value="1"/></emitter>
    </shape>
</scene>
